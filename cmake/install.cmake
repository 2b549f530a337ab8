# cmake --install: headers, libraries, executables and a CMake package so that
# find_package(benchlog CONFIG) gives the benchlog:: targets.
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/libformat/include/benchlog DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT benchlog-targets NAMESPACE benchlog:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/benchlog)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/benchlogConfig.cmake.in
  ${PROJECT_BINARY_DIR}/benchlogConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/benchlog)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/benchlogConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/benchlogConfig.cmake ${PROJECT_BINARY_DIR}/benchlogConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/benchlog)
