# The pictures and figures of the documentation. Native builds only: the
# cross builds of tools/portability (32-bit, s390x under qemu) compare every
# scene's renders with the native build's already, and the gallery would only
# repeat that, slowly.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
raylab_add_shell_test(docs.gallery test_gallery.sh)
raylab_add_shell_test(docs.gallery_tool run_python.sh test_gallery_tool.py)
raylab_add_shell_test(docs.plots run_python.sh test_plots.py)
