# The `pawprint` command-line tool. Each subcommand is one file in commands/ (discovered); those
# that need the simulator are in commands/sim/ and are built with PAWPRINT_WITH_MUJOCO=ON only
# (with OFF, without_simulator.cpp keeps their names: they exit 2 saying so).
file(GLOB pawprint_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
if(PAWPRINT_WITH_MUJOCO)
  file(GLOB pawprint_sim_command_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/commands/sim/*.cpp)
else()
  set(pawprint_sim_command_sources without_simulator.cpp)
endif()
add_executable(pawprint main.cpp command_support.cpp ${pawprint_command_sources}
               ${pawprint_sim_command_sources})
target_include_directories(pawprint PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pawprint PRIVATE pawprint_framework CLI11::CLI11 nlohmann_json::nlohmann_json
                      spdlog::spdlog)
if(TARGET pawprint_vision)
  target_link_libraries(pawprint PRIVATE pawprint_vision)
endif()
target_compile_definitions(pawprint PRIVATE PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(PAWPRINT_WITH_MUJOCO)
  target_link_libraries(pawprint PRIVATE pawprint_sim pawprint_reach_report)
  pawprint_link_plugins(pawprint SIMULATOR)
else()
  pawprint_link_plugins(pawprint)
endif()
# Put the tool at the top of the build tree: `./build/pawprint ...`.
set_target_properties(pawprint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The same name the installed package exports (examples/external_plugin's tests run it).
add_executable(pawprint::pawprint ALIAS pawprint)
