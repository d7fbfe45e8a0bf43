pawprint_add_test(test_skills SOURCES skills_test.cpp reach_zone_test.cpp)
# reach_zone_test.cpp runs `pawprint reach-zone` (tool_run.hpp).
add_dependencies(test_skills pawprint)
# The skills end to end in the simulator (only with PAWPRINT_WITH_MUJOCO=ON).
pawprint_add_test(test_reach_episode SIMULATOR
  SOURCES skill_sequence.cpp reach_episode_test.cpp LIBRARIES pawprint_reach_report)
# The reach mission's CI sample (docs/background.md §10; 10 simulated episodes of
# configs/reach_mark.yaml, ~45 s): its own binary so
# `ctest -R ReachCiSample` runs (or skips) it alone.
pawprint_add_test(test_reach_sample SIMULATOR SOURCES reach_sample_test.cpp
  LIBRARIES pawprint_reach_report)
# go_to_posture's planted-feet transition judged by the simulator's paw positions (~10 s).
pawprint_add_test(test_posture_transition SIMULATOR SOURCES skill_sequence.cpp
  posture_transition_test.cpp)
