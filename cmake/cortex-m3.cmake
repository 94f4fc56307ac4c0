# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# CMake toolchain file: Cortex-M3 (mps2-an385), arm-none-eabi-gcc, picolibc.
set(FXRT_CROSS_CPU cortex-m3)
include("${CMAKE_CURRENT_LIST_DIR}/cross_toolchain.cmake")
