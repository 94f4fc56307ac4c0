# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# CMake toolchain file: Cortex-M4F, hard float (mps2-an386), arm-none-eabi-gcc, picolibc.
set(FXRT_CROSS_CPU cortex-m4f)
include("${CMAKE_CURRENT_LIST_DIR}/cross_toolchain.cmake")
