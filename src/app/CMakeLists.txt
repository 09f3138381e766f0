target_sources(raylab_core PRIVATE options.c output.c progress.c run.c)
