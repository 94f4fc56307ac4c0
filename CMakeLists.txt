# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt with CMake (3.16 or newer): the static library fxrt (fxrt::fxrt), the
# built-in scenes fxrt_scenes (fxrt::scenes), the desktop programs fxrt and
# nff2c (not when cross-compiling), and install() with an exported package for
# find_package(fxrt CONFIG).  The source lists are mk/sources.mk's, the lists
# Make builds from.  docs/PACKAGING.md tells how to use each way in.
#
# Cache options:
#   FXRT_NUMBER               fixed (default), float or double
#   FXRT_CONFIG_FILE          a header of fxrt options (include/fxrt_options.h)
#   FXRT_PROFILE              tiny or full: the header include/fxrt/profiles/NAME.h
#                             instead (docs/OPTIONS.md "Profiles"); empty: none
#   FXRT_WARNINGS_AS_ERRORS   -Werror on fxrt's own targets (ON at top level)
cmake_minimum_required(VERSION 3.16)

# ESP-IDF reads this file as a component's: register the library and stop.
if(ESP_PLATFORM)
    include("${CMAKE_CURRENT_LIST_DIR}/cmake/esp_idf.cmake")
    return()
endif()

# The version is include/fxrt_version.h's FXRT_VERSION.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/fxrt_version.h" fxrt_version_line
     REGEX "^#define FXRT_VERSION \"[0-9]+\\.[0-9]+\\.[0-9]+\"")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" fxrt_version "${fxrt_version_line}")
project(fxrt VERSION ${fxrt_version} DESCRIPTION "A fixed-point Whitted ray tracer in C99" LANGUAGES C)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(fxrt_top_level ON)
else()
    set(fxrt_top_level OFF)
endif()
if(fxrt_top_level AND NOT CMAKE_CROSSCOMPILING AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "The build type" FORCE)
endif()

set(FXRT_NUMBER fixed CACHE STRING "fxrt's number type: fixed, float or double")
set_property(CACHE FXRT_NUMBER PROPERTY STRINGS fixed float double)
set(FXRT_CONFIG_FILE "" CACHE FILEPATH "A header of fxrt options, or empty for the defaults")
set(FXRT_PROFILE "" CACHE STRING "fxrt's profile: tiny, full, or empty for none")
set_property(CACHE FXRT_PROFILE PROPERTY STRINGS "" tiny full)
option(FXRT_WARNINGS_AS_ERRORS "Warnings as errors on fxrt's targets" ${fxrt_top_level})

include(GNUInstallDirs)
include(cmake/fxrt_sources.cmake)
include(cmake/fxrt_targets.cmake)
include(cmake/fxrt_install.cmake)
