pawprint_add_plugin(NAME wait STAGE skill SOURCES wait.cpp)
