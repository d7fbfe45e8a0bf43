foreach(lib no_entry_point wrong_api_version duplicate_name)
  add_library(pawprint_test_lib_${lib} SHARED libraries/${lib}.cpp)
  target_link_libraries(pawprint_test_lib_${lib} PRIVATE pawprint_framework)
  set_target_properties(pawprint_test_lib_${lib} PROPERTIES CXX_VISIBILITY_PRESET hidden)
endforeach()

pawprint_add_test(test_framework
  SOURCES fake_plugins.cpp registry_test.cpp params_test.cpp plugin_library_test.cpp
          config_errors_test.cpp pipeline_test.cpp scheduler_test.cpp simulator_commands_test.cpp
          self_occlusion_test.cpp floor_check_test.cpp)
add_dependencies(test_framework pawprint pawprint_example_plugin pawprint_test_lib_no_entry_point
                 pawprint_test_lib_wrong_api_version pawprint_test_lib_duplicate_name)
# Build-folder paths only where they are used, so the other files compile alike in every build
# folder (tests/support/build_paths.hpp).
set_source_files_properties(plugin_library_test.cpp PROPERTIES COMPILE_DEFINITIONS
  "PAWPRINT_EXAMPLE_PLUGIN=\"$<TARGET_FILE:pawprint_example_plugin>\";PAWPRINT_TEST_LIB_NO_ENTRY=\"$<TARGET_FILE:pawprint_test_lib_no_entry_point>\";PAWPRINT_TEST_LIB_WRONG_VERSION=\"$<TARGET_FILE:pawprint_test_lib_wrong_api_version>\";PAWPRINT_TEST_LIB_DUPLICATE=\"$<TARGET_FILE:pawprint_test_lib_duplicate_name>\"")
# Which build this is: the simulator's commands exit 2 without it.
if(PAWPRINT_WITH_MUJOCO)
  set(pawprint_with_mujoco 1)
else()
  set(pawprint_with_mujoco 0)
endif()
set_source_files_properties(simulator_commands_test.cpp PROPERTIES
  COMPILE_DEFINITIONS PAWPRINT_WITH_MUJOCO=${pawprint_with_mujoco})

# docs/config_reference.md and every shipped config against the registry of all built-in plugins,
# mujoco_sim included: only with PAWPRINT_WITH_MUJOCO=ON.
pawprint_add_test(test_docs SIMULATOR SOURCES docs_test.cpp fake_plugins.cpp)
