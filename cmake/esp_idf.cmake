# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt as an ESP-IDF component: CMakeLists.txt includes this file, and returns,
# when ESP-IDF's build reads the component (ESP_PLATFORM set).  The library's
# sources are mk/sources.mk's LIB_SRCS; the built-in scenes and the desktop
# programs are not part of the component.  Options: a project passes
# -DFXRT_NUMBER=... or FXRT_CONFIG_FILE through idf_build_set_property(COMPILE_DEFINITIONS ...).
include("${CMAKE_CURRENT_LIST_DIR}/fxrt_sources.cmake")
get_filename_component(fxrt_esp_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
fxrt_sources(fxrt_esp_srcs "${fxrt_esp_root}" LIB_SRCS)
idf_component_register(SRCS ${fxrt_esp_srcs} INCLUDE_DIRS include PRIV_INCLUDE_DIRS src)
