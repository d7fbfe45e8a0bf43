# An out-of-tree plugin, built here only so the tests can load it. A user's own plugin builds the
# same way against an installed or built pawprint_framework.
add_library(pawprint_example_plugin SHARED red_centroid_detector.cpp)
target_link_libraries(pawprint_example_plugin PRIVATE pawprint_framework)
set_target_properties(pawprint_example_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden)
