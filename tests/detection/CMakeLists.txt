# Detection: the pawprint_vision helpers, both detection plugins against generated frames with
# known ground truth, the conformance suite over every registered detector, the straightforward
# sliding-window reference for color_mask, and the `pawprint detect` command.
pawprint_add_test(test_detection
  SOURCES
    scene.cpp
    reference_color_mask.cpp
    detector_harness.cpp
    vision_test.cpp
    scenes_test.cpp
    color_mask_test.cpp
    hough_shape_test.cpp
    conformance_test.cpp
    cases_test.cpp
    detect_command_test.cpp
    floor_check_images_test.cpp
  LIBRARIES pawprint_vision)
add_dependencies(test_detection pawprint)
