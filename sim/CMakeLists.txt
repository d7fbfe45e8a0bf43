# pawprint_sim: the ERS-7 in MuJoCo (Debian libmujoco-dev 2.2.2), rendered offscreen by OSMesa —
# worlds, the MJCF builder, renderer, simulator and supervisor, floor survey, episode runner and
# evaluation (its sampling draws from the reach zone of pawprint_skill_support). A shared library like the framework; the mujoco_sim backend plugin, the simulator
# commands of the `pawprint` tool, the simulator tests and bench/simulator link it. Only built with
# PAWPRINT_WITH_MUJOCO=ON. MuJoCo and OSMesa stay private: no public header includes them.
# mujoco's CMake target needs libqhull-dev installed (its include dir is listed in the target).
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pawprint_add_library(sim LAYER sim SOURCES ${sim_sources}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  PUBLIC_LIBRARIES pawprint_framework pawprint_skill_support nlohmann_json::nlohmann_json
  PRIVATE_LIBRARIES mujoco::mujoco PkgConfig::OSMESA pawprint_vision)  # vision: colour, PNG, overlay
