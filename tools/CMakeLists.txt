# Command-line tools that live beside raylab: image comparison, strip joining,
# benchmarks and fuzz harnesses. Each owner adds its own file below.
foreach(part imgtools geombench fuzz bench editors models)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
