# Must fail to configure (tests/layers/CMakeLists.txt): a core-layer library linking a runtime one.
cmake_minimum_required(VERSION 3.25)
project(layer_violation VERSION 0.0.1 LANGUAGES CXX)
include(GNUInstallDirs)
set(PAWPRINT_BUILD_TESTS OFF)
include(${PAWPRINT_CMAKE_DIR}/PawprintPlugin.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/empty.cpp "")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include)
pawprint_add_library(high LAYER runtime SOURCES ${CMAKE_CURRENT_BINARY_DIR}/empty.cpp
  INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
pawprint_add_library(low LAYER core SOURCES ${CMAKE_CURRENT_BINARY_DIR}/empty.cpp
  INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include PUBLIC_LIBRARIES pawprint_high)
pawprint_check_layers()
