# mujoco_sim: the ERS-7 in MuJoCo (Debian libmujoco-dev 2.2.2), rendered offscreen by OSMesa.
# mujoco's CMake target needs libqhull-dev installed (its include dir is listed in the target).
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# PNG output for `pawprint sim snapshot` (until pawprint_vision's writer is merged).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
pawprint_add_plugin(NAME mujoco_sim STAGE backend
  SOURCES mujoco_sim.cpp simulator.cpp world.cpp snapshot.cpp
  LIBRARIES mujoco::mujoco PkgConfig::OSMESA opencv_core opencv_imgcodecs)
