# pawprint_kinematics: the robot model (description loader, forward kinematics, centre of mass),
# the exact leg IK, stance, polygons, balance, paw choice and camera geometry. Core only.
file(GLOB kinematics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pawprint_add_library(kinematics LAYER lib SOURCES ${kinematics_sources}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  PUBLIC_LIBRARIES pawprint_core)
