pawprint_add_plugin(NAME head_sweep STAGE skill SOURCES head_sweep.cpp LIBRARIES pawprint_skill_support)
