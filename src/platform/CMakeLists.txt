# The platform layer (platform.h, docs/portability.md): one implementation,
# chosen at the top level. posix.c alone asks for the POSIX headers (it
# defines _POSIX_C_SOURCE itself).
target_sources(raylab_core PRIVATE ${RAYLAB_PLATFORM_USED}.c)
set_property(GLOBAL PROPERTY RAYLAB_PLATFORM_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/${RAYLAB_PLATFORM_USED}.c)
# Worker processes for -j (process.h): posix_process.c, or iso_process.c
# that starts none.
target_sources(raylab_core PRIVATE ${RAYLAB_PLATFORM_USED}_process.c)
