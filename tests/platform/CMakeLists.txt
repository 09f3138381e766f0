# The platform layer (src/platform, docs/portability.md) and the
# overflow-checked allocators.
raylab_add_suite(platform test_platform.c)
raylab_add_suite(process test_process.c)
