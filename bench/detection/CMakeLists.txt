# Google Benchmark for the detection plugins; prints the ratios against the project's targets
# (docs/background.md §10).
# Run: build/bench/detection/bench_detection [--benchmark_repetitions=5]
set(detection_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/detection)
add_executable(bench_detection
  detection_bench.cpp
  ${detection_tests}/scene.cpp
  ${detection_tests}/reference_color_mask.cpp)
target_include_directories(bench_detection PRIVATE ${detection_tests})
target_link_libraries(bench_detection PRIVATE pawprint_framework pawprint_vision benchmark::benchmark)
pawprint_link_plugins(bench_detection)
# Same optimisation level as the plugins' pixel loops, so the "read every byte" floor is compiled
# as well as the code measured against it.
set_source_files_properties(detection_bench.cpp PROPERTIES COMPILE_OPTIONS "-O3")
