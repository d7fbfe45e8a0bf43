pawprint_add_test(test_skills SOURCES skills_test.cpp skill_sequence.cpp reach_episode_test.cpp)
