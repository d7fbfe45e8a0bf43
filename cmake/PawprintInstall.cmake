# `cmake --install`: the libraries and their headers (pawprint_add_library installs those), the
# tool, the robot descriptions, the plugin-building helpers, and the CMake package, so that an
# out-of-tree plugin does
#   find_package(pawprint 0.1 REQUIRED)
#   target_link_libraries(my_plugin PRIVATE pawprint::framework)
# (tests/install builds examples/external_plugin exactly that way against a scratch prefix).
include(CMakePackageConfigHelpers)

install(TARGETS pawprint EXPORT pawprintTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/configs/robots/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pawprint/robots)

set(pawprint_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pawprint)
install(EXPORT pawprintTargets NAMESPACE pawprint:: DESTINATION ${pawprint_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/pawprintConfig.cmake.in
  ${CMAKE_BINARY_DIR}/pawprintConfig.cmake INSTALL_DESTINATION ${pawprint_cmake_dir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/pawprintConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/pawprintConfig.cmake ${CMAKE_BINARY_DIR}/pawprintConfigVersion.cmake
        DESTINATION ${pawprint_cmake_dir})
