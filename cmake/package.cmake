# The installed package: find_package(unpile CONFIG) and pkg-config.
include(CMakePackageConfigHelpers)

set(UNPILE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/unpile)
install(EXPORT unpileTargets NAMESPACE unpile:: DESTINATION ${UNPILE_CMAKE_DIR})
configure_package_config_file(cmake/unpileConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/unpileConfig.cmake
                              INSTALL_DESTINATION ${UNPILE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/unpileConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/unpileConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/unpileConfigVersion.cmake
        DESTINATION ${UNPILE_CMAKE_DIR})

# Static archives are listed dependents first, so a plain `-l` order links.
set(UNPILE_PC_LIBS "")
foreach(module learning exchange simulation sensing report worlds decision statics contacts refine io scene geometry)
  string(APPEND UNPILE_PC_LIBS " -lunpile_${module}")
endforeach()
file(RELATIVE_PATH UNPILE_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/unpile.pc.in ${CMAKE_CURRENT_BINARY_DIR}/unpile.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/unpile.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
