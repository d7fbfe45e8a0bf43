# expect: 4:10: error: plugins.load[0]: cannot load plugin library 'tests/config_errors/libs/libmissing.so': no such file
schema_version: 1
plugins:
  load: [libs/libmissing.so]
behavior: { plugin: hold_posture }
