# The image stage: the format registry (image.c), byte sources and sinks,
# ByteRun1, and one file per format. The list is also published as a global
# property (absolute paths) so tools/fuzz.cmake can compile the same sources
# with the fuzzer's instrumentation.
set(raylab_image_sources image.c source.c sink.c byterun.c iff.c tga.c ppm.c png.c)
target_sources(raylab_core PRIVATE ${raylab_image_sources})

list(TRANSFORM raylab_image_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_property(GLOBAL PROPERTY RAYLAB_IMAGE_SOURCES ${raylab_image_sources})

# PNG is optional (top-level find_package(PNG)); without it the registry
# reports the format as unavailable and says how to get it.
if(PNG_FOUND)
  target_link_libraries(raylab_core PRIVATE PNG::PNG)
  target_compile_definitions(raylab_core PRIVATE RAYLAB_HAVE_PNG=1)
  set_property(GLOBAL PROPERTY RAYLAB_IMAGE_HAVE_PNG ON)
endif()
