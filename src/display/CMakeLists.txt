# Live displays (2.6, 4.12.5). The modes build as an object library of their
# own, so that the X11 and SDL headers, and the definitions saying which modes
# exist, reach only the files that need them; the objects then join
# raylab_core, and the libraries follow it to whatever links raylab_core.
add_library(raylab_display OBJECT display.c null.c)
raylab_target_options(raylab_display)
target_include_directories(raylab_display PRIVATE ${PROJECT_SOURCE_DIR}/include)

if(X11_FOUND)
  target_sources(raylab_display PRIVATE x11.c)
  set_property(SOURCE x11.c APPEND PROPERTY COMPILE_DEFINITIONS _POSIX_C_SOURCE=200809L)
  target_link_libraries(raylab_display PUBLIC X11::X11)
  set_property(SOURCE display.c APPEND PROPERTY COMPILE_DEFINITIONS RAYLAB_DISPLAY_HAVE_X11)
  # libX11 1.8 added XSetIOErrorExitHandler, which lets the display survive a
  # broken connection (xkill); older ones exit the process then.
  include(CheckSymbolExists)
  set(CMAKE_REQUIRED_INCLUDES ${X11_INCLUDE_DIR})
  set(CMAKE_REQUIRED_LIBRARIES ${X11_X11_LIB})
  check_symbol_exists(XSetIOErrorExitHandler X11/Xlib.h RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
  if(RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER)
    set_property(SOURCE x11.c APPEND PROPERTY COMPILE_DEFINITIONS RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER)
  endif()
endif()

if(SDL2_FOUND AND TARGET SDL2::SDL2)
  target_sources(raylab_display PRIVATE sdl.c)
  set_property(SOURCE sdl.c APPEND PROPERTY COMPILE_DEFINITIONS _POSIX_C_SOURCE=200809L)
  # Only SDL's headers: sdl.c loads the library itself when the display
  # opens (dlopen), so renders without it do not pay for loading it.
  get_target_property(sdl_includes SDL2::SDL2 INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(raylab_display PRIVATE ${sdl_includes})
  target_link_libraries(raylab_display PUBLIC ${CMAKE_DL_LIBS})
  set_property(SOURCE display.c APPEND PROPERTY COMPILE_DEFINITIONS RAYLAB_DISPLAY_HAVE_SDL)
endif()

target_link_libraries(raylab_core PRIVATE raylab_display)
