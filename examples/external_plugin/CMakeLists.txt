# An out-of-tree plugin: a detector in its own shared library, with its own tests. It builds the
# same way in two places:
#   - on its own, against an installed Pawprint (cmake --install build --prefix P, then
#     cmake -S examples/external_plugin -B b -DCMAKE_PREFIX_PATH=P): tests/install does exactly
#     that in CI;
#   - inside the Pawprint build (tests/ adds this folder), where the same targets exist as aliases.
cmake_minimum_required(VERSION 3.25)
project(red_centroid_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT TARGET pawprint::framework)
  find_package(pawprint 0.1 REQUIRED)
endif()

add_library(pawprint_example_plugin SHARED red_centroid_detector.cpp)
target_link_libraries(pawprint_example_plugin PRIVATE pawprint::framework)
# Only the entry point (PAWPRINT_PLUGIN_LIBRARY) needs to be visible.
set_target_properties(pawprint_example_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden)

# The plugin's own tests: a unit test that loads the library and runs the detector on drawn
# frames, and the pawprint tool listing it and checking a config that uses it.
find_package(GTest REQUIRED)
enable_testing()
add_executable(red_centroid_test red_centroid_test.cpp)
target_link_libraries(red_centroid_test PRIVATE pawprint::framework GTest::gtest GTest::gtest_main)
target_compile_definitions(red_centroid_test PRIVATE
  RED_CENTROID_LIBRARY="$<TARGET_FILE:pawprint_example_plugin>")
add_dependencies(red_centroid_test pawprint_example_plugin)
add_test(NAME red_centroid.unit COMMAND red_centroid_test)

add_test(NAME red_centroid.listed_by_pawprint
  COMMAND pawprint::pawprint plugins --stage detection --load $<TARGET_FILE:pawprint_example_plugin>)
set_tests_properties(red_centroid.listed_by_pawprint PROPERTIES
  PASS_REGULAR_EXPRESSION "red_centroid +example: centroid")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/red_centroid.yaml CONTENT
"schema_version: 1
plugins: { load: [$<TARGET_FILE:pawprint_example_plugin>] }
pipeline:
  detection: { plugin: red_centroid, params: { margin: 70 } }
")
add_test(NAME red_centroid.config_checked_by_pawprint
  COMMAND pawprint::pawprint check ${CMAKE_CURRENT_BINARY_DIR}/red_centroid.yaml)
