# How the in-tree libraries and plugins are built, and the layer rule between them.
#
# pawprint_add_library(<name> LAYER <core|lib|runtime|support|sim> SOURCES <files...> INCLUDE <dir>
#                      [PUBLIC_LIBRARIES <targets...>] [PRIVATE_LIBRARIES <targets...>])
#   A shared library pawprint_<name> (alias pawprint::<name>, installed and exported under that
#   name) whose public headers are the ones under INCLUDE (pawprint/<area>/*.hpp).
# pawprint_add_plugin(NAME <name> STAGE <stage> [SIMULATOR] SOURCES <files...>
#                     [LIBRARIES <targets...>])
#   An in-tree plugin as an OBJECT library, so that its registration (a static object in its .cpp)
#   is always linked: a plain static archive would let the linker drop it. The plugin's folder is
#   a PRIVATE include path: its headers are its own. A plugin that offers API to the tool or tests
#   puts it under <folder>/include/pawprint/<plugin>/ (PUBLIC). SIMULATOR: the plugin needs the
#   simulator (pawprint_sim, MuJoCo); it is linked only where asked for.
# pawprint_link_plugins(<target> [SIMULATOR])
#   Links every in-tree plugin into an executable (the pawprint tool, tests, benchmarks); with
#   SIMULATOR also the simulator's (mujoco_sim), which exist with PAWPRINT_WITH_MUJOCO=ON only.
# pawprint_check_layers()
#   Fails the configure step if a library or plugin links one of the same or a higher layer
#   (docs/architecture.md, "What may include what"):
#     core < lib (kinematics, vision) < runtime < support (skill_support) < sim < plugin < app
#   A plugin links no other plugin; only executables (app) link plugins.
define_property(GLOBAL PROPERTY PAWPRINT_PLUGINS
  BRIEF_DOCS "in-tree plugin OBJECT libraries" FULL_DOCS "in-tree plugin OBJECT libraries")
define_property(GLOBAL PROPERTY PAWPRINT_SIM_PLUGINS
  BRIEF_DOCS "in-tree plugins that need the simulator"
  FULL_DOCS "in-tree plugin OBJECT libraries that need the simulator")
define_property(GLOBAL PROPERTY PAWPRINT_LIBRARIES
  BRIEF_DOCS "in-tree pawprint libraries" FULL_DOCS "in-tree pawprint libraries")
define_property(TARGET PROPERTY PAWPRINT_LAYER
  BRIEF_DOCS "layer of a pawprint target" FULL_DOCS "core, lib, runtime, sim, plugin or app")

set(PAWPRINT_LAYERS core lib runtime support sim plugin app)

function(pawprint_add_library name)
  cmake_parse_arguments(L "" "LAYER;INCLUDE" "SOURCES;PUBLIC_LIBRARIES;PRIVATE_LIBRARIES" ${ARGN})
  if(NOT L_LAYER OR NOT L_SOURCES OR NOT L_INCLUDE)
    message(FATAL_ERROR "pawprint_add_library(${name}) needs LAYER, SOURCES and INCLUDE")
  endif()
  set(target pawprint_${name})
  add_library(${target} SHARED ${L_SOURCES})
  add_library(pawprint::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} PAWPRINT_LAYER ${L_LAYER}
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${L_INCLUDE}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC_LIBRARIES} PRIVATE ${L_PRIVATE_LIBRARIES})
  set_property(GLOBAL APPEND PROPERTY PAWPRINT_LIBRARIES ${target})
  install(TARGETS ${target} EXPORT pawprintTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${L_INCLUDE}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  pawprint_check_headers(${target} ${L_INCLUDE})
endfunction()

function(pawprint_add_plugin)
  cmake_parse_arguments(P "SIMULATOR" "NAME;STAGE" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT P_NAME OR NOT P_STAGE OR NOT P_SOURCES)
    message(FATAL_ERROR "pawprint_add_plugin needs NAME, STAGE and SOURCES")
  endif()
  set(target pawprint_plugin_${P_NAME})
  add_library(${target} OBJECT ${P_SOURCES})
  target_link_libraries(${target} PUBLIC pawprint_framework ${P_LIBRARIES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include/pawprint/${P_NAME})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON PAWPRINT_LAYER plugin)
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

# Every public header of a library compiles on its own with only that library's link interface:
# a core header that includes a kinematics header, or a header that forgets an include, fails the
# build here rather than in some user's plugin. Built with the tests (one object per header).
function(pawprint_check_headers target include_dir)
  if(NOT PAWPRINT_BUILD_TESTS OR PAWPRINT_SANITIZE)
    return()
  endif()
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${include_dir}/*.hpp)
  set(sources "")
  foreach(header IN LISTS headers)
    file(RELATIVE_PATH rel ${include_dir} ${header})
    string(MAKE_C_IDENTIFIER ${rel} id)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${rel}\"\n")
    list(APPEND sources ${source})
  endforeach()
  if(sources)
    add_library(${target}_header_check OBJECT ${sources})
    # Only the library's own interface: its include root and what it links PUBLIC.
    target_link_libraries(${target}_header_check PRIVATE ${target})
  endif()
endfunction()

function(pawprint_layer_rank layer out)
  list(FIND PAWPRINT_LAYERS "${layer}" rank)
  set(${out} ${rank} PARENT_SCOPE)
endfunction()

function(pawprint_check_layers)
  get_property(libraries GLOBAL PROPERTY PAWPRINT_LIBRARIES)
  get_property(plugins GLOBAL PROPERTY PAWPRINT_PLUGINS)
  get_property(sim_plugins GLOBAL PROPERTY PAWPRINT_SIM_PLUGINS)
  list(APPEND plugins ${sim_plugins})
  set(problems "")
  foreach(target IN LISTS libraries plugins)
    get_target_property(layer ${target} PAWPRINT_LAYER)
    pawprint_layer_rank(${layer} rank)
    get_target_property(deps ${target} LINK_LIBRARIES)
    if(NOT deps)
      continue()
    endif()
    foreach(dep IN LISTS deps)
      if(NOT TARGET ${dep})
        continue()
      endif()
      get_target_property(aliased ${dep} ALIASED_TARGET)
      if(aliased)
        set(dep ${aliased})
      endif()
      get_target_property(dep_layer ${dep} PAWPRINT_LAYER)
      if(NOT dep_layer)
        continue()  # a third-party target
      endif()
      pawprint_layer_rank(${dep_layer} dep_rank)
      if(NOT dep_rank LESS rank)
        string(APPEND problems
               "\n  ${target} (layer ${layer}) links ${dep} (layer ${dep_layer})")
      endif()
    endforeach()
  endforeach()
  if(problems)
    message(FATAL_ERROR "Pawprint layer rule broken (core < lib < runtime < support < sim < plugin < app; "
                        "see docs/architecture.md):${problems}")
  endif()
endfunction()
