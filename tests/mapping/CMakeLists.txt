pawprint_add_test(test_mapping SOURCES calibration_test.cpp lookup_table_test.cpp cli_test.cpp)
add_dependencies(test_mapping pawprint)
target_link_libraries(test_mapping PRIVATE nlohmann_json::nlohmann_json pawprint_vision)

# Both mappers against the simulator's ground truth (only with PAWPRINT_WITH_MUJOCO=ON).
if(PAWPRINT_WITH_MUJOCO)
  pawprint_add_test(test_mapping_sim SIMULATOR SOURCES survey_test.cpp cli_sim_test.cpp)
  add_dependencies(test_mapping_sim pawprint)
  target_link_libraries(test_mapping_sim PRIVATE nlohmann_json::nlohmann_json pawprint_vision)
endif()
