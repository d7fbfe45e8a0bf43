# The installed package works for a plugin author: install this build into a scratch prefix,
# build examples/external_plugin on its own against it (find_package(pawprint)), and run that
# project's tests, which load the plugin with the installed `pawprint`. Not under the sanitizers
# (the example would need the same instrumentation to link against the installed libraries).
if(PAWPRINT_SANITIZE)
  return()
endif()
add_test(NAME Install.ExternalPluginBuildsAndRunsAgainstTheInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DEXAMPLE_DIR=${CMAKE_SOURCE_DIR}/examples/external_plugin
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/external_plugin.cmake)
# Installing copies the whole build's libraries: run alone, so no other test sees a half-written
# prefix (it is private to this test anyway) and the build is not competing for the two cores.
set_tests_properties(Install.ExternalPluginBuildsAndRunsAgainstTheInstalledPackage PROPERTIES
  TIMEOUT 600 RUN_SERIAL TRUE)
