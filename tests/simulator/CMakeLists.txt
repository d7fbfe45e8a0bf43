# The simulator (pawprint_sim, mujoco_sim) and its MJCF builder: only with PAWPRINT_WITH_MUJOCO=ON.
pawprint_add_test(test_simulator SIMULATOR SOURCES simulator_test.cpp mjcf_test.cpp
  self_occlusion_test.cpp floor_check_test.cpp)
