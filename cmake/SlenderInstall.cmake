# Installs headers, the module libraries and a CMake package: find_package(slender).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY include/slender DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${SLENDER_MODULE_TARGETS} slender_all EXPORT slenderTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT slenderTargets NAMESPACE slender:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slender)
install(DIRECTORY robots scenes data DESTINATION ${CMAKE_INSTALL_DATADIR}/slender)

configure_package_config_file(cmake/slenderConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/slenderConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slender)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/slenderConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slenderConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/slenderConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slender)
