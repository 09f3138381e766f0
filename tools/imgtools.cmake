# The image tools, built beside raylab in ${PROJECT_BINARY_DIR}/tools:
#   rl-imgdiff  compare two images with the golden-image tolerance
#   rl-join     join strips rendered separately into one image
#   rl-convert  convert between the formats RayLab reads and writes
add_library(raylab_imgtools_common STATIC ${CMAKE_CURRENT_LIST_DIR}/imgtools_common.c)
raylab_posix_target(raylab_imgtools_common)
target_link_libraries(raylab_imgtools_common PUBLIC raylab_core)
target_include_directories(raylab_imgtools_common PUBLIC ${PROJECT_SOURCE_DIR}/src)

foreach(tool imgdiff:rl-imgdiff stripjoin:rl-join imgconv:rl-convert)
  string(REPLACE ":" ";" parts ${tool})
  list(GET parts 0 source)
  list(GET parts 1 name)
  add_executable(${name} ${CMAKE_CURRENT_LIST_DIR}/${source}.c)
  raylab_posix_target(${name})
  target_link_libraries(${name} PRIVATE raylab_imgtools_common)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
endforeach()
