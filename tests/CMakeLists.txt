# One gtest executable per test folder; each folder has its own CMakeLists.txt using
# pawprint_add_test(). Folders are discovered. tests/support/ holds headers shared by them.
# SIMULATOR: the executable needs the simulator (pawprint_sim, the mujoco_sim plugin); with
# PAWPRINT_WITH_MUJOCO=OFF it is not built (and its tests do not exist).
set(PAWPRINT_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)
function(pawprint_add_test name)
  cmake_parse_arguments(T "SIMULATOR" "" "SOURCES;LIBRARIES" ${ARGN})
  if(T_SIMULATOR AND NOT PAWPRINT_WITH_MUJOCO)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE pawprint_framework GTest::gtest GTest::gtest_main GTest::gmock
                        ${T_LIBRARIES})
  if(T_SIMULATOR)
    target_link_libraries(${name} PRIVATE pawprint_sim)
    pawprint_link_plugins(${name} SIMULATOR)
  else()
    pawprint_link_plugins(${name})
  endif()
  target_include_directories(${name} PRIVATE ${PAWPRINT_TEST_SUPPORT_DIR})
  target_compile_definitions(${name} PRIVATE
    PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
                       "PAWPRINT_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

file(GLOB pawprint_test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT pawprint_test_lists)
foreach(list_file IN LISTS pawprint_test_lists)
  get_filename_component(dir ${list_file} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
