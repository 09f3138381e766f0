# The display stage: registry unit tests, and live tests under Xvfb driven by
# display_driver (docs/display.md, "How the Xvfb tests work").
raylab_add_suite(display test_display.c)

add_executable(display_driver display_driver.c)
raylab_posix_target(display_driver)
target_link_libraries(display_driver PRIVATE raylab_core)

if(X11_FOUND)
  add_executable(x11_send_event x11_send_event.c)
  raylab_posix_target(x11_send_event)
  target_link_libraries(x11_send_event PRIVATE X11::X11)
  set(x11_send_event_path $<TARGET_FILE:x11_send_event>)
else()
  set(x11_send_event_path none)
endif()

raylab_program_path(driver_path display_driver)
# Each script skips (77) when its mode is not built or a tool is missing.
raylab_add_shell_test(display.x11 test_x11_display.sh 1
  ${driver_path} ${x11_send_event_path} "${RAYLAB_X11_HAVE_IO_ERROR_EXIT_HANDLER}")
raylab_add_shell_test(display.sdl test_x11_display.sh 2
  ${driver_path} ${x11_send_event_path} "")
raylab_add_shell_test(display.nodisplay test_no_display.sh ${driver_path})
raylab_add_shell_test(display.raylab_x11 test_raylab_x11.sh ${x11_send_event_path})
