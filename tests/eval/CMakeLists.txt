# pawprint eval's parts (pawprint_sim): only with PAWPRINT_WITH_MUJOCO=ON.
pawprint_add_test(test_eval SIMULATOR SOURCES eval_test.cpp LIBRARIES pawprint_reach_report)
# Its `eval merge` test runs the tool (tool_run.hpp).
if(TARGET test_eval)
  add_dependencies(test_eval pawprint)
endif()
