target_sources(raylab_core PRIVATE image.c)
