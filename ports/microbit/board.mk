# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# BBC micro:bit v1: nRF51822, Cortex-M0, 256 KB flash, 16 KB RAM, 16 MHz.
BOARDS += microbit
BOARD_CPU_microbit := cortex-m0
BOARD_ARCH_microbit := arm
BOARD_MAP_microbit := 0x0,0x40000,0x20000000,0x4000
BOARD_QEMU_microbit := qemu-system-arm -M microbit
BOARD_TICK_NS_X1000_microbit := 62500
