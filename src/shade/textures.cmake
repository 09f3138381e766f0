target_sources(raylab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/texture.c)
