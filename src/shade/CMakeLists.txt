# Textures: colormaps, patterns, noise, texture transforms, image maps.
include(${CMAKE_CURRENT_SOURCE_DIR}/textures.cmake)
# The shading model.
target_sources(raylab_core PRIVATE lighting.c srgb.c)
