# The pipeline stages, one folder each, build into one static library that the
# command line, the tests and the tools link against.
add_library(raylab_core STATIC)
raylab_target_options(raylab_core)
target_include_directories(raylab_core
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(raylab_core PUBLIC RAYLAB_VERSION="${PROJECT_VERSION}")
find_library(MATH_LIBRARY m)
if(MATH_LIBRARY)
  target_link_libraries(raylab_core PUBLIC ${MATH_LIBRARY})
endif()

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
