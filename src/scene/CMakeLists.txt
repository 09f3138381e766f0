target_sources(raylab_core PRIVATE scene.c)
