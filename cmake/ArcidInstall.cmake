include(CMakePackageConfigHelpers)
install(EXPORT arcidTargets NAMESPACE arcid:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arcid)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/arcidConfig.cmake.in
  ${PROJECT_BINARY_DIR}/arcidConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arcid)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/arcidConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/arcidConfig.cmake ${PROJECT_BINARY_DIR}/arcidConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arcid)
