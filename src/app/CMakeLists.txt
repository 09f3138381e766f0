target_sources(raylab_core PRIVATE options.c output.c progress.c run.c)
# Several tracer processes (-j); in a build with tests, the hook that kills
# a worker on request (RAYLAB_TEST_KILL_WORKER, tests/cli/test_jobs_faults.sh).
target_sources(raylab_core PRIVATE jobs.c)
if(BUILD_TESTING)
  target_compile_definitions(raylab_core PRIVATE RAYLAB_TEST_HOOKS=1)
endif()
