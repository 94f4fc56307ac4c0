# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# CMake toolchain file: Cortex-M0 (micro:bit v1), arm-none-eabi-gcc, picolibc.
set(FXRT_CROSS_CPU cortex-m0)
include("${CMAKE_CURRENT_LIST_DIR}/cross_toolchain.cmake")
