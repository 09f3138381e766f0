target_sources(raylab_core PRIVATE render.c)
