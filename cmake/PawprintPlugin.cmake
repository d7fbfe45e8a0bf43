# pawprint_add_plugin(NAME <name> STAGE <stage> [SIMULATOR] SOURCES <files...>
#                     [LIBRARIES <targets...>])
#   Builds an in-tree plugin as an OBJECT library, so that its registration (a static object in
#   its .cpp) is always linked: a plain static archive would let the linker drop it. SIMULATOR:
#   the plugin needs the simulator (pawprint_sim, MuJoCo); it is linked only where asked for.
# pawprint_link_plugins(<target> [SIMULATOR])
#   Links every in-tree plugin into an executable (the pawprint tool, tests, benchmarks); with
#   SIMULATOR also the simulator's (mujoco_sim), which exist with PAWPRINT_WITH_MUJOCO=ON only.
define_property(GLOBAL PROPERTY PAWPRINT_PLUGINS
  BRIEF_DOCS "in-tree plugin OBJECT libraries" FULL_DOCS "in-tree plugin OBJECT libraries")
define_property(GLOBAL PROPERTY PAWPRINT_SIM_PLUGINS
  BRIEF_DOCS "in-tree plugins that need the simulator"
  FULL_DOCS "in-tree plugin OBJECT libraries that need the simulator")

function(pawprint_add_plugin)
  cmake_parse_arguments(P "SIMULATOR" "NAME;STAGE" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_NAME OR NOT P_STAGE OR NOT P_SOURCES)
    message(FATAL_ERROR "pawprint_add_plugin needs NAME, STAGE and SOURCES")
  endif()
  set(target pawprint_plugin_${P_NAME})
  add_library(${target} OBJECT ${P_SOURCES})
  target_link_libraries(${target} PUBLIC pawprint_framework ${P_LIBRARIES})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE ON)
  if(P_SIMULATOR)
    set_property(GLOBAL APPEND PROPERTY PAWPRINT_SIM_PLUGINS ${target})
  else()
    set_property(GLOBAL APPEND PROPERTY PAWPRINT_PLUGINS ${target})
  endif()
endfunction()

function(pawprint_link_plugins target)
  cmake_parse_arguments(L "SIMULATOR" "" "" ${ARGN})
  get_property(plugins GLOBAL PROPERTY PAWPRINT_PLUGINS)
  if(L_SIMULATOR)
    get_property(sim_plugins GLOBAL PROPERTY PAWPRINT_SIM_PLUGINS)
    list(APPEND plugins ${sim_plugins})
  endif()
  foreach(plugin IN LISTS plugins)
    target_link_libraries(${target} PRIVATE ${plugin})
  endforeach()
endfunction()
