# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# CMake toolchain file: RV32IMAC (QEMU virt), riscv64-unknown-elf-gcc, picolibc.
set(FXRT_CROSS_CPU rv32imac)
include("${CMAKE_CURRENT_LIST_DIR}/cross_toolchain.cmake")
