# Google Benchmark for the mapping plugins: one pixel to the floor, amortised over a batch.
# Run: build/bench/mapping/bench_mapping [--benchmark_repetitions=5]
add_executable(bench_mapping mapping_bench.cpp)
target_link_libraries(bench_mapping PRIVATE pawprint_framework benchmark::benchmark)
target_compile_definitions(bench_mapping PRIVATE PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
pawprint_link_plugins(bench_mapping)
