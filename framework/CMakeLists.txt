# The framework core: interfaces, registry, configuration, scheduler, events and the kinematics
# library. A shared library, so that external plugins and the executable share one registry.
file(GLOB_RECURSE framework_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pawprint_framework SHARED ${framework_sources})
target_include_directories(pawprint_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pawprint_framework
  PUBLIC Eigen3::Eigen yaml-cpp Boost::headers fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog ${CMAKE_DL_LIBS})
target_compile_definitions(pawprint_framework PUBLIC PAWPRINT_VERSION="${PROJECT_VERSION}")

# Image helpers that need OpenCV (colour model, frame files, PNG I/O, overlays) live apart so the
# core does not depend on OpenCV.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vision/CMakeLists.txt)
  add_subdirectory(vision)
endif()
