# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# card.c as a user's CMake project builds it: fxrt by add_subdirectory (FXRT_DIR,
# default the checkout this folder is in) or, with -DFXRT_FIND=ON, an installed
# fxrt by find_package (CMAKE_PREFIX_PATH).  CARD_LINK_OPTIONS: a board's link
# options, for a cross build.  scripts/check_cmake.sh builds it all three ways.
cmake_minimum_required(VERSION 3.16)
project(card LANGUAGES C)
set(FXRT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "The fxrt checkout for add_subdirectory")
option(FXRT_FIND "Use an installed fxrt (find_package) instead of FXRT_DIR" OFF)
if(FXRT_FIND)
    find_package(fxrt 0.3 CONFIG REQUIRED)
else()
    add_subdirectory("${FXRT_DIR}" fxrt)
endif()
add_executable(card card.c)
target_link_libraries(card PRIVATE fxrt::scenes fxrt::fxrt)
target_link_options(card PRIVATE ${CARD_LINK_OPTIONS})
