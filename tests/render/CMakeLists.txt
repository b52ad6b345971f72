# Renderer tests: OSMesa only, no display needed.
riemlab_add_test(render_offscreen_test test_offscreen.cpp LIBS riemlab_render LABELS render)
riemlab_add_test(render_geodesic_test test_geodesic_pixels.cpp LIBS riemlab_scenes LABELS render)
riemlab_add_test(render_heatmap_test test_heatmap_values.cpp LIBS riemlab_scenes LABELS render)
riemlab_add_test(render_shader_test test_shader_errors.cpp LIBS riemlab_render LABELS render)
riemlab_add_test(render_scene_file_test test_scene_file.cpp LIBS riemlab_scenes LABELS render)
riemlab_add_test(render_geometry_test test_camera_mesh_png.cpp LIBS riemlab_render LABELS render)
# The command itself, from the library the `riemlab` binary links (app/CMakeLists.txt).
riemlab_add_test(render_command_test test_render_command.cpp LIBS riemlab_commands LABELS render)
riemlab_add_test(render_field_grid_test test_field_grid.cpp LIBS riemlab_scenes LABELS render)
riemlab_add_test(render_png_test test_png_encoder.cpp LIBS riemlab_render LABELS render)
riemlab_add_test(render_scene_limits_test test_scene_limits.cpp LIBS riemlab_scenes LABELS render)
