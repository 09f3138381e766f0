# Primitives and CSG (quadrics.cmake), triangles, meshes and the hierarchy (mesh.cmake).
foreach(part quadrics mesh)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
