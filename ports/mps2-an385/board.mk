# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Arm MPS2 with the AN385 image: Cortex-M3, 4 MB flash and RAM, 25 MHz.
BOARDS += mps2-an385
BOARD_CPU_mps2-an385 := cortex-m3
BOARD_ARCH_mps2-an385 := arm
BOARD_MAP_mps2-an385 := 0x0,0x400000,0x20000000,0x400000
BOARD_QEMU_mps2-an385 := qemu-system-arm -M mps2-an385
BOARD_TICK_NS_X1000_mps2-an385 := 40000
