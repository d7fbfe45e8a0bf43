# The layer rule fails the build, not only the docs (docs/architecture.md, "What may include
# what"). Two negative tests:
#   - a plugin that includes another plugin's private header does not compile: the object below
#     is built like an in-tree plugin (only its own folder private, linking what plugins link)
#     and is excluded from the normal build; the test builds it and expects the build to fail;
#   - a library that links a higher layer fails the configure step (pawprint_check_layers()).
add_library(layer_test_private_include OBJECT EXCLUDE_FROM_ALL includes_private_header.cpp)
# It links the state_machine plugin itself: what a plugin exports (its include/) is visible, its
# folder is not.
target_link_libraries(layer_test_private_include PRIVATE pawprint_plugin_state_machine)
add_test(NAME Layers.APluginCannotIncludeAnotherPluginsPrivateHeader
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_test_private_include)
set_tests_properties(Layers.APluginCannotIncludeAnotherPluginsPrivateHeader PROPERTIES
  PASS_REGULAR_EXPRESSION "machine.hpp: No such file or directory" RUN_SERIAL TRUE)

add_test(NAME Layers.ALibraryLinkingAHigherLayerFailsTheConfigureStep
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/link_violation
          -B ${CMAKE_CURRENT_BINARY_DIR}/link_violation -DPAWPRINT_CMAKE_DIR=${CMAKE_SOURCE_DIR}/cmake)
set_tests_properties(Layers.ALibraryLinkingAHigherLayerFailsTheConfigureStep PROPERTIES
  PASS_REGULAR_EXPRESSION "pawprint_low \\(layer core\\) links pawprint_high \\(layer runtime\\)")
