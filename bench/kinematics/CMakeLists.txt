# Exact leg IK against Orocos KDL's ChainIkSolverPos_LMA on the same chains, in one binary.
# Run: ./build/bench/kinematics/bench_kinematics  (KDL is found as in tests/kinematics).
find_package(orocos_kdl REQUIRED)
add_executable(bench_kinematics ik_bench.cpp)
target_link_libraries(bench_kinematics PRIVATE pawprint_framework benchmark::benchmark
                      ${orocos_kdl_LIBRARIES})
target_include_directories(bench_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(bench_kinematics PRIVATE PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
