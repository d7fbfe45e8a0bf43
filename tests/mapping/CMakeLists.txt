pawprint_add_test(test_mapping
  SOURCES calibration_test.cpp lookup_table_test.cpp survey_test.cpp cli_test.cpp)
add_dependencies(test_mapping pawprint)
target_compile_definitions(test_mapping PRIVATE PAWPRINT_TOOL="$<TARGET_FILE:pawprint>")
target_link_libraries(test_mapping PRIVATE nlohmann_json::nlohmann_json pawprint_vision)
