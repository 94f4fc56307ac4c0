# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# cmake --install: the library and the scenes' library, the public headers (and
# the configuration header, when there is one), the programs, and the package
# for find_package(fxrt CONFIG): fxrtConfig.cmake, fxrtConfigVersion.cmake and
# the exported targets fxrt::fxrt and fxrt::scenes.
#
# Version compatibility: SameMinorVersion.  Before 1.0 a change of the minor
# version may break programs (include/fxrt_version.h), so find_package(fxrt 0.3)
# accepts 0.3.x only.
include(CMakePackageConfigHelpers)
set(fxrt_package_dir "${CMAKE_INSTALL_LIBDIR}/cmake/fxrt")

install(TARGETS fxrt fxrt_scenes EXPORT fxrtTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
    FILES_MATCHING PATTERN "*.h")
if(FXRT_CONFIG_FILE)
    install(FILES "${fxrt_config_path}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
endif()
if(fxrt_programs)
    install(TARGETS ${fxrt_programs} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

install(EXPORT fxrtTargets NAMESPACE fxrt:: DESTINATION "${fxrt_package_dir}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/fxrtConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/fxrtConfig.cmake" INSTALL_DESTINATION "${fxrt_package_dir}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fxrtConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/fxrtConfig.cmake" "${PROJECT_BINARY_DIR}/fxrtConfigVersion.cmake"
    DESTINATION "${fxrt_package_dir}")
