pawprint_add_plugin(NAME go_to_posture STAGE skill SOURCES go_to_posture.cpp
  LIBRARIES pawprint_skill_support spdlog::spdlog)
