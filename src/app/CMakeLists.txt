target_sources(raylab_core PRIVATE options.c)
