cmake_minimum_required(VERSION 3.25)
project(pawprint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(PAWPRINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PAWPRINT_BUILD_TESTS "Build the tests" ON)
option(PAWPRINT_BUILD_BENCH "Build the Google Benchmark binaries in bench/" ON)
# OFF: no MuJoCo or OSMesa; no sim/ library, mujoco_sim backend, simulator tests or
# bench/simulator. The pawprint tool's simulator commands then exit 2 saying so.
option(PAWPRINT_WITH_MUJOCO "Build the MuJoCo simulator (sim/, the mujoco_sim backend)" ON)

add_compile_options(-Wall -Wextra -Werror)
# __FILE__ relative to the repo, so plugin sources read the same in every checkout.
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)
# Line tables only (-g1): function, file and line in backtraces and reports, at less compile and
# link time than full debug info; the optimisation level, and so the code, is unchanged.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
if(PAWPRINT_SANITIZE)
  # -O1 with line tables only: about 40 % less compile time than -O2 -g (the sanitizer build is
  # the slowest part of CI), and the reports still name function, file and line.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12's -Wmaybe-uninitialized gives false positives inside Boost.Signals2 (boost::optional)
  # when the sanitizers change inlining; the normal build keeps the warning as an error.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything comes from Debian packages listed in scripts/debian-packages.txt.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)
include(cmake/PawprintPlugin.cmake)
# Installed binaries find the installed libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Layers, lowest first (docs/architecture.md): core < lib < runtime < support < sim < plugin < app.
add_subdirectory(framework)
add_subdirectory(libs/kinematics)
add_subdirectory(libs/vision)
if(PAWPRINT_WITH_MUJOCO)
  add_subdirectory(sim)
endif()

# Plugins and behaviours are discovered: a new folder with a CMakeLists.txt is all it takes.
file(GLOB pawprint_plugin_lists CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/plugins/*/*/CMakeLists.txt)
list(SORT pawprint_plugin_lists)
foreach(list_file IN LISTS pawprint_plugin_lists)
  get_filename_component(dir ${list_file} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

add_subdirectory(tools/pawprint)
pawprint_check_layers()
include(cmake/PawprintInstall.cmake)

if(PAWPRINT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(examples/external_plugin)
  add_subdirectory(tests)
endif()

if(PAWPRINT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB pawprint_bench_lists CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*/CMakeLists.txt)
  list(SORT pawprint_bench_lists)
  foreach(list_file IN LISTS pawprint_bench_lists)
    get_filename_component(dir ${list_file} DIRECTORY)
    add_subdirectory(${dir})
  endforeach()
endif()
