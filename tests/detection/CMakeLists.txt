# Detection: the pawprint_vision helpers, both detection plugins against generated frames with
# known ground truth, the conformance suite over every registered detector, and the
# straightforward sliding-window reference for color_mask.
pawprint_add_test(test_detection
  SOURCES
    scene.cpp
    reference_color_mask.cpp
    detector_harness.cpp
    test_vision.cpp
    test_scenes.cpp
    test_color_mask.cpp
    test_conformance.cpp
    test_cases.cpp
  LIBRARIES pawprint_vision)
