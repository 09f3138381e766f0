# Textures (textures.cmake), the shading model (lighting.cmake) and the sRGB
# curve (srgb.cmake).
foreach(part textures lighting srgb)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
