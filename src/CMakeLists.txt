# The pipeline stages, one folder each, build into one static library that the
# command line, the tests and the tools link against.
add_library(raylab_core STATIC)
raylab_target_options(raylab_core)
target_include_directories(raylab_core
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(raylab_core PUBLIC RAYLAB_VERSION="${PROJECT_VERSION}")
# libm by name: the linker then takes the one of the target's word size
# (-m32) or kind (-static), wherever the C library keeps it.
include(CheckLibraryExists)
check_library_exists(m sqrt "" RAYLAB_HAVE_LIBM)
if(RAYLAB_HAVE_LIBM)
  target_link_libraries(raylab_core PUBLIC m)
endif()

add_subdirectory(platform)
add_subdirectory(util)
add_subdirectory(parse)
add_subdirectory(scene)
add_subdirectory(geom)
add_subdirectory(shade)
add_subdirectory(render)
add_subdirectory(image)
add_subdirectory(display)
add_subdirectory(app)

add_executable(raylab main.c)
raylab_target_options(raylab)
target_include_directories(raylab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raylab PRIVATE raylab_core)
