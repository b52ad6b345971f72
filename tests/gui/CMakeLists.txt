# The explorer (riemlab gui). Two binaries:
#   test_gui_parts   its pure parts, no window: input events, camera control, picking on the sphere,
#                    covariance ellipses, contours, teaching steps, the figure scene model and
#                    the figures' typed fields
#   test_gui_window  the riemlab binary driven under xvfb-run (a virtual X server): screenshots
#                    against the headless render, replayed drags, the transport switch, bad input.
#                    These fail (never skip) if xvfb-run is missing: `make test` installs xvfb.
riemlab_add_test(test_gui_parts
  UNITY test_input_events.cpp test_camera_and_picking.cpp test_covariance_and_contours.cpp
        test_figure_model.cpp test_figure_fields.cpp test_panel_throttle.cpp
  LIBS riemlab_gui)

# Under the sanitizers: Mesa's GLX driver (swrast_dri.so, from libgl1-mesa-dri) is dlclose'd when
# GLFW terminates, while blocks it allocated are still pointed to from its globals. LeakSanitizer
# then no longer sees those globals and reports the blocks as leaks in "<unknown module>", which
# GCC 12's LeakSanitizer cannot suppress. Preloading the driver keeps it mapped until exit: the
# blocks stay reachable, nothing is reported and nothing needs suppressing. (make sanitize passes
# verify_asan_link_order=0, which a preload before libasan needs.)
set(gui_window_environment "")
if(RIEMLAB_SANITIZE)
  find_file(RIEMLAB_MESA_GLX_DRIVER swrast_dri.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(RIEMLAB_MESA_GLX_DRIVER)
    set(gui_window_environment "LD_PRELOAD=${RIEMLAB_MESA_GLX_DRIVER}")
  else()
    message(WARNING "swrast_dri.so not found: under the sanitizers, test_gui_window will report "
                    "Mesa's allocations as leaks in <unknown module>")
  endif()
endif()
riemlab_add_test(test_gui_window UNITY test_gui_window.cpp test_gui_data_mode.cpp LIBS riemlab_gui
                 ENVIRONMENT "${gui_window_environment}")
target_compile_definitions(test_gui_window PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(test_gui_window riemlab)
riemlab_add_test(test_gui_frame_report test_frame_report.cpp LIBS riemlab_gui)
riemlab_add_test(test_gui_redraw test_gui_redraw.cpp LIBS riemlab_gui
                 ENVIRONMENT "${gui_window_environment}")
target_compile_definitions(test_gui_redraw PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(test_gui_redraw riemlab)
riemlab_add_test(test_event_limits SANITIZE test_event_limits.cpp LIBS riemlab_gui)
