# The interactive explorer behind `riemlab gui`: a GLFW window, the renderer's scene drawn into the
# 3-D view, Dear ImGui panels, input (live or replayed), picking on the sphere, teaching mode.
add_library(riemlab_gui STATIC
  camera_controller.cpp
  camera_text.cpp
  conditioning_lens.cpp
  covariance_2d.cpp
  data_model.cpp
  data_model_state.cpp
  data_panel.cpp
  difference_panel.cpp
  display_settings.cpp
  explorer.cpp
  fit_job.cpp
  figure_model.cpp
  figure_panel.cpp
  figure_parameters.cpp
  frame_times.cpp
  glfw_input.cpp
  gui_app.cpp
  gui_options.cpp
  imgui_platform.cpp
  input_event.cpp
  json_path.cpp
  panels.cpp
  plain_scene_model.cpp
  product_teaching.cpp
  replay_schedule.cpp
  scene_fingerprint.cpp
  scene_registry.cpp
  session_files.cpp
  sphere_picking.cpp
  teaching.cpp
  window_layers.cpp
)
target_include_directories(riemlab_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_gui
  PUBLIC riemlab_engine riemlab_render_window riemlab_figures riemlab_show riemlab_scenes
  PRIVATE riemlab_warnings)
riemlab_use_pch(riemlab_gui engine)
riemlab_unity(riemlab_gui)
