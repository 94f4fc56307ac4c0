# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# QEMU's virt machine, 32-bit: RV32IMAC, 1 MB flash and RAM; minstret counts.
BOARDS += virt-rv32
BOARD_CPU_virt-rv32 := rv32imac
BOARD_ARCH_virt-rv32 := riscv
BOARD_MAP_virt-rv32 := 0x80000000,0x100000,0x80100000,0x100000
BOARD_QEMU_virt-rv32 := qemu-system-riscv32 -M virt -bios none
BOARD_TICK_NS_X1000_virt-rv32 := 1000
