# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Arm MPS2 with the AN386 image: Cortex-M4F (single-precision FPU), 25 MHz.
BOARDS += mps2-an386
BOARD_CPU_mps2-an386 := cortex-m4f
BOARD_ARCH_mps2-an386 := arm
BOARD_MAP_mps2-an386 := 0x0,0x400000,0x20000000,0x400000
BOARD_QEMU_mps2-an386 := qemu-system-arm -M mps2-an386
BOARD_TICK_NS_X1000_mps2-an386 := 40000
