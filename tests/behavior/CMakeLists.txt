pawprint_add_test(test_behavior
  SOURCES state_machine_test.cpp fake_skills.cpp ../framework/fake_plugins.cpp)
add_dependencies(test_behavior pawprint)
