# mujoco_sim: the ERS-7 in MuJoCo (Debian libmujoco-dev 2.2.2), rendered offscreen by OSMesa.
# mujoco's CMake target needs libqhull-dev installed (its include dir is listed in the target).
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pawprint_add_plugin(NAME mujoco_sim STAGE backend
  SOURCES mujoco_sim.cpp simulator.cpp world.cpp snapshot.cpp floor_survey.cpp episode.cpp
          evaluation.cpp
  LIBRARIES mujoco::mujoco PkgConfig::OSMESA pawprint_vision pawprint_skill_support)
# TEMPORARY until the sim library lands: the tool and the tests include the simulator's headers.
target_include_directories(pawprint_plugin_mujoco_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
