# Renderer tests: offscreen, no display needed, by the default headless backend (OSMesa here);
# those that draw run a second time with RIEMLAB_HEADLESS=egl when EGL is built in
# (riemlab_test_under_egl), so both backends are tested on a machine that has both.
#
# riemlab_test_under_egl(TARGET [AREA]): TARGET's test cases registered once more as
# "TARGET (EGL): ...", run with RIEMLAB_HEADLESS=egl, labelled AREA-egl (default render-egl: one
# label, which both `ctest -L render` and `ctest -L egl` select). (A function, so that
# tests/figures uses it too.)
function(riemlab_test_under_egl target)
  if(NOT RIEMLAB_HEADLESS_EGL)
    return()
  endif()
  set(area render)
  if(ARGC GREATER 1)
    set(area ${ARGV1})
  endif()
  set(labels ${area}-egl)
  # --name egl only makes the discovery's arguments, and so its generated file, differ from the
  # first registration's.
  catch_discover_tests(${target} TEST_PREFIX "${target} (EGL): " EXTRA_ARGS --warn NoTests --name egl
                       TEST_LIST ${target}_EGL_TESTS
                       PROPERTIES ENVIRONMENT RIEMLAB_HEADLESS=egl LABELS "${labels}")
endfunction()

riemlab_add_test(render_headless_test test_headless.cpp LIBS riemlab_render LABELS render)
riemlab_test_under_egl(render_headless_test)
riemlab_add_test(render_offscreen_test test_offscreen.cpp LIBS riemlab_render LABELS render)
riemlab_test_under_egl(render_offscreen_test)
riemlab_add_test(render_geodesic_test test_geodesic_pixels.cpp LIBS riemlab_scenes LABELS render)
riemlab_test_under_egl(render_geodesic_test)
riemlab_add_test(render_heatmap_test test_heatmap_values.cpp LIBS riemlab_scenes LABELS render)
riemlab_test_under_egl(render_heatmap_test)
riemlab_add_test(render_shader_test test_shader_errors.cpp LIBS riemlab_render LABELS render)
riemlab_add_test(render_scene_file_test SANITIZE test_scene_file.cpp LIBS riemlab_scenes LABELS render)
riemlab_add_test(render_geometry_test test_camera_mesh_png.cpp LIBS riemlab_render LABELS render)
# The command itself, from the library the `riemlab` binary links (app/CMakeLists.txt).
riemlab_add_test(render_command_test test_render_command.cpp LIBS riemlab_commands LABELS render)
riemlab_add_test(render_field_grid_test test_field_grid.cpp LIBS riemlab_scenes LABELS render)
riemlab_add_test(render_png_test test_png_encoder.cpp LIBS riemlab_render LABELS render)
# The ticks and the chart layout that uses them (render/chart_layout.hpp).
riemlab_add_test(render_ticks_test SANITIZE UNITY test_ticks.cpp test_chart_layout.cpp LIBS riemlab_render
                 LABELS render)
riemlab_add_test(render_scene_limits_test SANITIZE test_scene_limits.cpp LIBS riemlab_scenes LABELS render)
# The scene's field list (render/scene_fields.hpp) against the structs themselves, and the limits
# check that walks it.
riemlab_add_test(render_scene_fields_test UNITY test_scene_fields.cpp test_scene_bounds.cpp
                 LIBS riemlab_scenes LABELS render)
