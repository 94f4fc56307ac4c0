# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The part every board CPU's toolchain file shares: the file sets
# FXRT_CROSS_CPU (a CPU of mk/cross.mk's CROSS_CPUS), then includes this one, which takes the compiler, the CPU flags and the
# optimisation from mk/cross.mk (CROSS_CC_, CROSS_FLAGS_, CROSS_OPT_ of the CPU),
# so a CMake cross build compiles as make cross-objects does.  The flags go to
# every compile and link (picolibc's specs are a link option too); a program
# adds its board's own link flags (memory map, crt0) itself.  Use:
#   cmake -B build-m0 -DCMAKE_TOOLCHAIN_FILE=<fxrt>/cmake/cortex-m0.cmake
set(CMAKE_SYSTEM_NAME Generic)
include("${CMAKE_CURRENT_LIST_DIR}/fxrt_sources.cmake")
set(fxrt_cross_mk "${CMAKE_CURRENT_LIST_DIR}/../mk/cross.mk")
fxrt_make_variable(fxrt_cross_cc "${fxrt_cross_mk}" "CROSS_CC_${FXRT_CROSS_CPU}")
fxrt_make_variable(fxrt_cross_flags "${fxrt_cross_mk}" "CROSS_FLAGS_${FXRT_CROSS_CPU}")
fxrt_make_variable(fxrt_cross_opt "${fxrt_cross_mk}" "CROSS_OPT_${FXRT_CROSS_CPU}")
list(JOIN fxrt_cross_flags " " fxrt_cross_flags)
list(JOIN fxrt_cross_opt " " fxrt_cross_opt)

set(CMAKE_C_COMPILER "${fxrt_cross_cc}")
if(fxrt_cross_cc MATCHES "^riscv")
    set(CMAKE_SYSTEM_PROCESSOR riscv)
else()
    set(CMAKE_SYSTEM_PROCESSOR arm)
endif()
set(CMAKE_C_FLAGS_INIT "${fxrt_cross_flags} ${fxrt_cross_opt}")
# No board to run a test program on while configuring: try_compile builds a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
