# The `pawprint` command-line tool. Each subcommand is one file in commands/ (discovered).
file(GLOB pawprint_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(pawprint main.cpp command_support.cpp ${pawprint_command_sources})
target_include_directories(pawprint PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pawprint PRIVATE pawprint_framework CLI11::CLI11 nlohmann_json::nlohmann_json
                      spdlog::spdlog)
if(TARGET pawprint_vision)
  target_link_libraries(pawprint PRIVATE pawprint_vision)
endif()
target_compile_definitions(pawprint PRIVATE PAWPRINT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
pawprint_link_plugins(pawprint)
# Put the tool at the top of the build tree: `./build/pawprint ...`.
set_target_properties(pawprint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The same name the installed package exports (examples/external_plugin's tests run it).
add_executable(pawprint::pawprint ALIAS pawprint)
