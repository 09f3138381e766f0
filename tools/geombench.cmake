# rl-bench-geom: the geometry benchmark (docs/performance.md, "Geometry").
# A tool, not a test: it times things, which tests must not.
add_executable(rl-bench-geom ${CMAKE_CURRENT_SOURCE_DIR}/bench_geom.c)
raylab_posix_target(rl-bench-geom)
target_include_directories(rl-bench-geom PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rl-bench-geom PRIVATE raylab_core)
