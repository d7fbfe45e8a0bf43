pawprint_add_test(test_skills SOURCES skills_test.cpp skill_sequence.cpp reach_episode_test.cpp)
# The reach mission's CI sample (docs/background.md §10; 10 simulated episodes of
# configs/reach_mark.yaml, ~45 s): its own binary so
# `ctest -R Issue7CiSample` runs (or skips) it alone.
pawprint_add_test(test_reach_sample SOURCES reach_sample_test.cpp)
