# pawprint_skill_support: what the skill plugins share (not a plugin): the commanded-posture
# helpers, the reach path (lift, hover, lower) that locate_mark checks and reach_paw follows, the
# reach zone (check_paw_reach, compute_reach_zone, its picture through pawprint_vision) and the
# reach_mark behaviour's blackboard keys. External skills may link it too.
pawprint_add_library(skill_support LAYER support
  SOURCES src/skill_support.cpp src/reach_path.cpp src/reach_zone.cpp src/reach_zone_picture.cpp
          src/stance_search.cpp
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  PUBLIC_LIBRARIES pawprint_core pawprint_kinematics
  PRIVATE_LIBRARIES pawprint_vision)
