target_sources(raylab_core PRIVATE error.c affine.c grow.c)
