pawprint_add_test(test_behavior
  SOURCES state_machine_test.cpp test_skills.cpp ../framework/test_plugins.cpp)
add_dependencies(test_behavior pawprint)
target_compile_definitions(test_behavior PRIVATE PAWPRINT_TOOL="$<TARGET_FILE:pawprint>")
