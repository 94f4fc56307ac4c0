# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt as a Zephyr module (zephyr/module.yml): with CONFIG_FXRT, a library of
# mk/sources.mk's LIB_SRCS, the public headers for everyone, src/ for the
# library only, and zephyr/Kconfig's options as FXRT_* definitions for the
# whole build, so the application and the library agree on them; with the tiny
# profile also its header, for the options Kconfig does not list.
if(CONFIG_FXRT)
    get_filename_component(fxrt_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
    include("${fxrt_root}/cmake/fxrt_sources.cmake")
    fxrt_sources(fxrt_zephyr_srcs "${fxrt_root}" LIB_SRCS)
    zephyr_library()
    zephyr_library_sources(${fxrt_zephyr_srcs})
    zephyr_include_directories("${fxrt_root}/include")
    zephyr_library_include_directories("${fxrt_root}/src")

    if(CONFIG_FXRT_NUMBER_DOUBLE)
        set(fxrt_number 2)
    elseif(CONFIG_FXRT_NUMBER_FLOAT)
        set(fxrt_number 1)
    else()
        set(fxrt_number 0)
    endif()
    set(fxrt_definitions FXRT_NUMBER=${fxrt_number} FXRT_MAX_DEPTH=${CONFIG_FXRT_MAX_DEPTH}
        FXRT_NFF_CHUNK=${CONFIG_FXRT_NFF_CHUNK})
    foreach(option DISPERSION RAY_TREE STATS SPHERES PLANES POLYGONS PATCHES CONES BVH PATTERNS BEER_LAMBERT
        AREA_LIGHTS GLOSS LENS EXACT_FRESNEL SCHLICK_FRESNEL NFF_DIRECTIVES TEXT)
        if(CONFIG_FXRT_${option})
            list(APPEND fxrt_definitions FXRT_${option}=1)
        else()
            list(APPEND fxrt_definitions FXRT_${option}=0)
        endif()
    endforeach()
    if(CONFIG_FXRT_PROFILE_TINY)
        list(APPEND fxrt_definitions "FXRT_CONFIG_FILE=\"fxrt/profiles/tiny.h\"")
    endif()
    zephyr_compile_definitions(${fxrt_definitions})
endif()
