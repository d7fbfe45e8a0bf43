# Detection: the pawprint_vision helpers, both detection plugins against generated frames with
# known ground truth, the conformance suite over every registered detector, the straightforward
# sliding-window reference for color_mask, and the `pawprint detect` command.
pawprint_add_test(test_detection
  SOURCES
    scene.cpp
    reference_color_mask.cpp
    detector_harness.cpp
    test_vision.cpp
    test_scenes.cpp
    test_color_mask.cpp
    test_hough_shape.cpp
    test_conformance.cpp
    test_cases.cpp
    test_detect_command.cpp
  LIBRARIES pawprint_vision)
add_dependencies(test_detection pawprint)
target_compile_definitions(test_detection PRIVATE PAWPRINT_TOOL="$<TARGET_FILE:pawprint>")
