# The framework: two shared libraries (shared, so that the tool and external plugins share one
# registry and one set of statics).
#   pawprint_core     core/     stage interfaces, value types, config nodes, parameters,
#                               diagnostics, events. Depends on no other pawprint library.
#   pawprint_framework runtime/ registry, external plugin libraries, pipeline loading, the
#                               scheduler, generated docs. Loads robot descriptions, so it links
#                               pawprint_kinematics; the floor check measures colour with
#                               pawprint_vision.
# The layer rule (docs/architecture.md) is checked by pawprint_check_layers() at configure time.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.cpp)
pawprint_add_library(core LAYER core SOURCES ${core_sources}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/core/include
  PUBLIC_LIBRARIES Eigen3::Eigen yaml-cpp Boost::headers fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(pawprint_core PUBLIC PAWPRINT_VERSION="${PROJECT_VERSION}")

file(GLOB runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/src/*.cpp)
pawprint_add_library(framework LAYER runtime SOURCES ${runtime_sources}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/runtime/include
  PUBLIC_LIBRARIES pawprint_core pawprint_kinematics
  PRIVATE_LIBRARIES pawprint_vision spdlog::spdlog ${CMAKE_DL_LIBS})
