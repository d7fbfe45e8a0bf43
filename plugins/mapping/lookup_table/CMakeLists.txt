pawprint_add_plugin(NAME lookup_table STAGE mapping
  SOURCES lookup_table_mapper.cpp lookup_table.cpp)
