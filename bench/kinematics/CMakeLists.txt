# Exact leg IK against Orocos KDL's ChainIkSolverPos_LMA on the same chains, in one binary.
# Run: ./build/bench/kinematics/bench_kinematics  (KDL is found as in tests/kinematics).
find_package(orocos_kdl REQUIRED)
add_executable(bench_kinematics ik_bench.cpp)
target_link_libraries(bench_kinematics PRIVATE pawprint_framework benchmark::benchmark
                      ${orocos_kdl_LIBRARIES})
target_include_directories(bench_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(bench_kinematics PRIVATE PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The robot's own silhouette per frame (body_shapes.hpp).
# Run: ./build/bench/kinematics/bench_silhouette
add_executable(bench_silhouette silhouette_bench.cpp)
target_link_libraries(bench_silhouette PRIVATE pawprint_kinematics benchmark::benchmark)
target_compile_definitions(bench_silhouette PRIVATE PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
