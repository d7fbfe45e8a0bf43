pawprint_add_plugin(NAME reach_paw STAGE skill SOURCES reach_paw.cpp LIBRARIES pawprint_skill_support)
