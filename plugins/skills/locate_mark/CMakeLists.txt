pawprint_add_plugin(NAME locate_mark STAGE skill SOURCES locate_mark.cpp locate_core.cpp
  LIBRARIES pawprint_skill_support)
