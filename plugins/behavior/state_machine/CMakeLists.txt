# The state_machine behaviour and its nested form, the state_machine skill (docs/behaviors.md).
pawprint_add_plugin(NAME state_machine STAGE behavior
  SOURCES state_machine.cpp machine.cpp definition.cpp
  LIBRARIES spdlog::spdlog)
