# Textures (4.4-4.7): colormaps, the pattern families, noise and
# turbulence, texture transforms, image maps, and the texture itself.
target_sources(raylab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/texture.c
  ${CMAKE_CURRENT_LIST_DIR}/colormap.c
  ${CMAKE_CURRENT_LIST_DIR}/noise.c
  ${CMAKE_CURRENT_LIST_DIR}/warp.c
  ${CMAKE_CURRENT_LIST_DIR}/imagemap.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_checker.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_rings.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_cells.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_marble.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_blurb.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_mandel.c
  ${CMAKE_CURRENT_LIST_DIR}/pattern_wood.c)
