target_sources(raylab_core PRIVATE camera.c trace.c render.c)
