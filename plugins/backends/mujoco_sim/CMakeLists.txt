# mujoco_sim: the backend plugin over the sim library (sim/: simulator, worlds, renderer, ...).
# Only with PAWPRINT_WITH_MUJOCO=ON; linked where pawprint_link_plugins(... SIMULATOR) asks.
if(NOT PAWPRINT_WITH_MUJOCO)
  return()
endif()
pawprint_add_plugin(NAME mujoco_sim STAGE backend SIMULATOR
  SOURCES mujoco_sim.cpp
  LIBRARIES pawprint_sim)
