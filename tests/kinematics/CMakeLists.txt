# Kinematics tests. Orocos KDL is a test-only dependency (an independent forward kinematics).
# Debian's liborocos-kdl-dev ships a config file that sets orocos_kdl_INCLUDE_DIRS and
# orocos_kdl_LIBRARIES (= orocos-kdl), and no imported target.
find_package(orocos_kdl REQUIRED)
pawprint_add_test(test_kinematics
  SOURCES robot_model_test.cpp leg_ik_test.cpp head_test.cpp stance_test.cpp loader_test.cpp
          kdl_test.cpp plugin_test.cpp cli_test.cpp body_shapes_test.cpp
  LIBRARIES ${orocos_kdl_LIBRARIES})
target_include_directories(test_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS})
add_dependencies(test_kinematics pawprint)
target_link_libraries(test_kinematics PRIVATE nlohmann_json::nlohmann_json)
