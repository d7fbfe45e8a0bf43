# expect: 1:1: error: the file is empty; expected a map with keys schema_version, plugins, robot, backend, scheduler, pipeline, behavior, mark
