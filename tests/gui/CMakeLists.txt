# The explorer (riemlab gui). Two binaries:
#   test_gui_parts   its pure parts, no window: input events, camera control, picking on the sphere,
#                    covariance ellipses, contours, teaching steps, the figure scene model
#   test_gui_window  the riemlab binary driven under xvfb-run (a virtual X server): screenshots
#                    against the headless render, replayed drags, the transport switch, bad input.
#                    These fail (never skip) if xvfb-run is missing: `make test` installs xvfb.
riemlab_add_test(test_gui_parts
  test_input_events.cpp
  test_camera_and_picking.cpp
  test_covariance_and_contours.cpp
  test_figure_model.cpp
  LIBS riemlab_gui)

riemlab_add_test(test_gui_window test_gui_window.cpp LIBS riemlab_gui)
target_compile_definitions(test_gui_window PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(test_gui_window riemlab)
