target_sources(raylab_core PRIVATE display.c)
