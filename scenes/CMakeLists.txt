# Scene files (JSON) -> render::Scene, with the engine for the geometry and the heatmap's field.
add_library(riemlab_scenes STATIC
  camera_json.cpp
  chart_json.cpp
  json_fields.cpp
  scene_builder.cpp
  scene_curves.cpp
  scene_file.cpp
  scene_gaussians.cpp
  scene_limits.cpp
  scene_markers.cpp
  scene_surfaces.cpp
  sphere_curves.cpp
  sphere_field.cpp
)
target_link_libraries(riemlab_scenes PUBLIC riemlab_engine riemlab_render PRIVATE riemlab_warnings)
riemlab_use_pch(riemlab_scenes engine)
riemlab_unity(riemlab_scenes)

# The figures: one pure builder per figure, the style, the writer (scenes/figures/).
add_subdirectory(figures)
