# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The targets of CMakeLists.txt: the library, the built-in scenes and the
# desktop programs, from mk/sources.mk's lists, with the options of the cache.
set(fxrt_root "${PROJECT_SOURCE_DIR}")
fxrt_sources(fxrt_lib_srcs "${fxrt_root}" LIB_SRCS)
fxrt_sources(fxrt_scene_srcs "${fxrt_root}" SCENE_SRCS)

# The Makefile's warnings (mk/warnings.mk) on fxrt's own code when fxrt is the
# top-level project or asked for -Werror; -std=c99 comes from C_STANDARD.
fxrt_make_variable(fxrt_warnings "${fxrt_root}/mk/warnings.mk" WARNINGS)
list(REMOVE_ITEM fxrt_warnings -std=c99)
if(NOT FXRT_WARNINGS_AS_ERRORS)
    list(REMOVE_ITEM fxrt_warnings -Werror)
endif()
if(NOT fxrt_top_level AND NOT FXRT_WARNINGS_AS_ERRORS)
    set(fxrt_warnings "")
endif()

function(fxrt_c_target target)
    set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(${target} PRIVATE ${fxrt_warnings})
endfunction()

add_library(fxrt STATIC ${fxrt_lib_srcs})
add_library(fxrt::fxrt ALIAS fxrt)
fxrt_c_target(fxrt)
target_include_directories(fxrt
    PUBLIC $<BUILD_INTERFACE:${fxrt_root}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${fxrt_root}/src)

# The options are public definitions: the library and every program that links
# it see the same FXRT_NUMBER and the same configuration header.
set(fxrt_number_fixed 0)
set(fxrt_number_float 1)
set(fxrt_number_double 2)
if(NOT DEFINED fxrt_number_${FXRT_NUMBER})
    message(FATAL_ERROR "FXRT_NUMBER is fixed, float or double, not '${FXRT_NUMBER}'")
endif()
target_compile_definitions(fxrt PUBLIC FXRT_NUMBER=${fxrt_number_${FXRT_NUMBER}})
if(FXRT_CONFIG_FILE)
    get_filename_component(fxrt_config_path "${FXRT_CONFIG_FILE}" ABSOLUTE)
    if(NOT EXISTS "${fxrt_config_path}")
        message(FATAL_ERROR "FXRT_CONFIG_FILE: no file ${fxrt_config_path}")
    endif()
    get_filename_component(fxrt_config_name "${fxrt_config_path}" NAME)
    get_filename_component(fxrt_config_dir "${fxrt_config_path}" DIRECTORY)
    target_compile_definitions(fxrt PUBLIC "FXRT_CONFIG_FILE=\"${fxrt_config_name}\"")
    target_include_directories(fxrt PUBLIC $<BUILD_INTERFACE:${fxrt_config_dir}>)
endif()
# A profile is a configuration header of fxrt's own, found on the public include
# path (include/fxrt/profiles/, installed with the other headers).  A header of
# the user's that wants a profile as its base includes it at its end.
if(NOT FXRT_PROFILE STREQUAL "")
    if(NOT EXISTS "${fxrt_root}/include/fxrt/profiles/${FXRT_PROFILE}.h")
        message(FATAL_ERROR "FXRT_PROFILE is tiny, full or empty, not '${FXRT_PROFILE}'")
    endif()
    if(FXRT_CONFIG_FILE)
        message(FATAL_ERROR "FXRT_PROFILE and FXRT_CONFIG_FILE together: set one; the header of "
                            "FXRT_CONFIG_FILE can #include \"fxrt/profiles/${FXRT_PROFILE}.h\" at its end")
    endif()
    target_compile_definitions(fxrt PUBLIC "FXRT_CONFIG_FILE=\"fxrt/profiles/${FXRT_PROFILE}.h\"")
endif()
# The float and double builds call the C library's sqrt, exp and the like.
if(NOT FXRT_NUMBER STREQUAL fixed)
    find_library(FXRT_LIBM m)
    if(FXRT_LIBM)
        target_link_libraries(fxrt PUBLIC m)
    endif()
endif()

add_library(fxrt_scenes STATIC ${fxrt_scene_srcs})
add_library(fxrt::scenes ALIAS fxrt_scenes)
fxrt_c_target(fxrt_scenes)
set_target_properties(fxrt_scenes PROPERTIES EXPORT_NAME scenes)
target_link_libraries(fxrt_scenes PUBLIC fxrt)

# The desktop programs (threads, stdio, files): fxrt in every number type,
# nff2c in the fixed build only, as the Makefile builds them.
set(fxrt_programs "")
if(NOT CMAKE_CROSSCOMPILING)
    set(THREADS_PREFER_PTHREAD_FLAG ON)
    find_package(Threads REQUIRED)
    fxrt_sources(fxrt_tool_srcs "${fxrt_root}" TOOL_SRCS)
    add_executable(fxrt_program ${fxrt_tool_srcs})
    set_target_properties(fxrt_program PROPERTIES OUTPUT_NAME fxrt)
    list(APPEND fxrt_programs fxrt_program)
    if(FXRT_NUMBER STREQUAL fixed)
        fxrt_sources(fxrt_nff2c_srcs "${fxrt_root}" NFF2C_SRCS)
        add_executable(nff2c ${fxrt_nff2c_srcs})
        list(APPEND fxrt_programs nff2c)
    endif()
    foreach(program IN LISTS fxrt_programs)
        fxrt_c_target(${program})
        target_link_libraries(${program} PRIVATE fxrt_scenes fxrt Threads::Threads)
        if(UNIX)
            target_link_libraries(${program} PRIVATE m)
        endif()
    endforeach()
endif()
