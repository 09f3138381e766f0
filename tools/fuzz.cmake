# libFuzzer harnesses, only with -DRAYLAB_FUZZ=ON and clang:
#   CC=clang cmake -S . -B build-fuzz -DRAYLAB_FUZZ=ON && cmake --build build-fuzz --target rl-fuzz-image
#   build-fuzz/tools/rl-fuzz-image -max_total_time=120 -max_len=4096 CORPUS_DIR
# (rl-fuzz-scene and rl-fuzz-mesh likewise.)
# The image sources (published by src/image/CMakeLists.txt) are compiled a
# second time into raylab_image_fuzz with the fuzzer's instrumentation, so
# the coverage it steers by reaches inside the readers.
if(NOT RAYLAB_FUZZ)
  return()
endif()
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "RAYLAB_FUZZ needs clang (configure with CC=clang): the fuzz harnesses are not built")
  return()
endif()

set(raylab_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
get_property(raylab_image_sources GLOBAL PROPERTY RAYLAB_IMAGE_SOURCES)
get_property(raylab_platform_source GLOBAL PROPERTY RAYLAB_PLATFORM_SOURCE)
add_library(raylab_image_fuzz STATIC ${raylab_image_sources} ${raylab_platform_source}
                                     ${PROJECT_SOURCE_DIR}/src/util/error.c)
target_include_directories(raylab_image_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(raylab_image_fuzz PRIVATE -Wall -Wextra -pedantic -ffp-contract=off ${raylab_fuzz_flags})
target_compile_definitions(raylab_image_fuzz PRIVATE _POSIX_C_SOURCE=200809L)
get_property(raylab_image_have_png GLOBAL PROPERTY RAYLAB_IMAGE_HAVE_PNG)
if(raylab_image_have_png)
  target_compile_definitions(raylab_image_fuzz PRIVATE RAYLAB_HAVE_PNG=1)
  target_link_libraries(raylab_image_fuzz PUBLIC PNG::PNG)
endif()

# raylab_fuzz_harness(NAME SOURCE LIBRARY): build/tools/NAME, a libFuzzer
# program over the instrumented LIBRARY.
set(raylab_fuzz_dir ${CMAKE_CURRENT_LIST_DIR}/fuzz)
function(raylab_fuzz_harness name source library)
  add_executable(${name} ${raylab_fuzz_dir}/${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE -Wall -Wextra -pedantic -fsanitize=fuzzer,address,undefined
                                         -fno-sanitize-recover=all -g)
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${library})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
endfunction()

raylab_fuzz_harness(rl-fuzz-image fuzz_image.c raylab_image_fuzz)

# The scene harness needs the whole library (parser, scene, geometry,
# shading, renderer) instrumented the same way.
get_target_property(raylab_core_sources raylab_core SOURCES)
add_library(raylab_core_fuzz STATIC ${raylab_core_sources})
target_include_directories(raylab_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/include
                                            PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(raylab_core_fuzz PRIVATE -Wall -Wextra -pedantic -ffp-contract=off ${raylab_fuzz_flags})
target_compile_definitions(raylab_core_fuzz PRIVATE _POSIX_C_SOURCE=200809L RAYLAB_VERSION="${PROJECT_VERSION}")
if(raylab_image_have_png)
  target_compile_definitions(raylab_core_fuzz PRIVATE RAYLAB_HAVE_PNG=1)
  target_link_libraries(raylab_core_fuzz PUBLIC PNG::PNG)
endif()
target_link_libraries(raylab_core_fuzz PUBLIC raylab_display m)

raylab_fuzz_harness(rl-fuzz-scene fuzz_scene.c raylab_core_fuzz)
# The mesh readers, through the same instrumented library.
raylab_fuzz_harness(rl-fuzz-mesh fuzz_mesh.c raylab_core_fuzz)
