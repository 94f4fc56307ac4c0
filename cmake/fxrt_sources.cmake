# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Reads a variable of one of fxrt's make fragments (mk/sources.mk, mk/cross.mk,
# mk/warnings.mk), so CMake builds from the lists Make builds from.  A fragment
# assigns with "NAME := words", continued over lines ending in a backslash;
# $(OTHER) of another variable of the same file is expanded.
#
#   fxrt_make_variable(OUT FILE NAME)  OUT: NAME's words, as a CMake list
#   fxrt_sources(OUT ROOT NAME)        OUT: mk/sources.mk's NAME, paths under ROOT
#
# The fragment is a configure dependency: CMake configures again when it changes.
include_guard(GLOBAL)

function(fxrt_make_variable out file name)
    file(READ "${file}" text)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
    string(REGEX REPLACE "\\\\\r?\n" " " text "${text}")
    string(REGEX MATCH "(^|\n)${name}[ \t]*:=([^\n]*)" found "${text}")
    if(NOT found)
        message(FATAL_ERROR "fxrt: no ${name} := in ${file}")
    endif()
    string(STRIP "${CMAKE_MATCH_2}" value)
    string(REGEX MATCHALL "\\$\\(([A-Za-z0-9_-]+)\\)" refs "${value}")
    foreach(ref IN LISTS refs)
        string(REGEX REPLACE "^\\$\\((.*)\\)$" "\\1" inner "${ref}")
        fxrt_make_variable(inner_value "${file}" "${inner}")
        list(JOIN inner_value " " inner_value)
        string(REPLACE "${ref}" "${inner_value}" value "${value}")
    endforeach()
    separate_arguments(value UNIX_COMMAND "${value}")
    set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(fxrt_sources out root name)
    fxrt_make_variable(names "${root}/mk/sources.mk" "${name}")
    list(TRANSFORM names PREPEND "${root}/")
    set(${out} "${names}" PARENT_SCOPE)
endfunction()
