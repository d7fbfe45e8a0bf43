# reach_report: what an episode of the reach skills reports beyond the behaviour's status (the
# chosen paw, the located target), read from their blackboard for the sim library's episode runner
# (pawprint/sim/episode.hpp, EpisodeProbe). Not a plugin: a small library that `pawprint run`,
# `pawprint eval` and the simulator tests link. Needs the simulator.
if(NOT PAWPRINT_WITH_MUJOCO)
  return()
endif()
add_library(pawprint_reach_report STATIC reach_report.cpp)
target_include_directories(pawprint_reach_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pawprint_reach_report PUBLIC pawprint_sim pawprint_skill_support)
set_property(TARGET pawprint_reach_report PROPERTY POSITION_INDEPENDENT_CODE ON)
