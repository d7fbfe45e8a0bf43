# pawprint_add_plugin(NAME <name> STAGE <stage> SOURCES <files...> [LIBRARIES <targets...>])
#   Builds an in-tree plugin as an OBJECT library, so that its registration (a static object in
#   its .cpp) is always linked: a plain static archive would let the linker drop it.
# pawprint_link_plugins(<target>)
#   Links every in-tree plugin into an executable (the pawprint tool, tests, benchmarks).
define_property(GLOBAL PROPERTY PAWPRINT_PLUGINS
  BRIEF_DOCS "in-tree plugin OBJECT libraries" FULL_DOCS "in-tree plugin OBJECT libraries")

function(pawprint_add_plugin)
  cmake_parse_arguments(P "" "NAME;STAGE" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_NAME OR NOT P_STAGE OR NOT P_SOURCES)
    message(FATAL_ERROR "pawprint_add_plugin needs NAME, STAGE and SOURCES")
  endif()
  set(target pawprint_plugin_${P_NAME})
  add_library(${target} OBJECT ${P_SOURCES})
  target_link_libraries(${target} PUBLIC pawprint_framework ${P_LIBRARIES})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE ON)
  set_property(GLOBAL APPEND PROPERTY PAWPRINT_PLUGINS ${target})
endfunction()

function(pawprint_link_plugins target)
  get_property(plugins GLOBAL PROPERTY PAWPRINT_PLUGINS)
  foreach(plugin IN LISTS plugins)
    target_link_libraries(${target} PRIVATE ${plugin})
  endforeach()
endfunction()
