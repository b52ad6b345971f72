# The paper's figures: one pure builder per figure (configuration -> scenes + numbers), drawn
# headlessly by the renderer and written as PNG + JSON. Used by `riemlab figures` and the image
# tests in tests/figures.
add_library(riemlab_figures STATIC
  config_reader.cpp
  figure_config.cpp
  figure_renderer.cpp
  figure_writer.cpp
  numbers_json.cpp
  canvas.cpp
  figure_style.cpp
  framing.cpp
  convergence.cpp
  panel.cpp
  registry.cpp
  sphere_drawing.cpp
  sphere_contours.cpp
  fig_maps.cpp
  fig_transport.cpp
  fig_product.cpp
  product_figure.cpp
  product_likelihood.cpp
  product_stationary.cpp
  fig_task_parameters.cpp
  fig_tpgmm.cpp
  fig_conditioning.cpp
  fig_bimanual.cpp
  fig_bimanual_crossval.cpp
  crossval_boxplot.cpp
  fig_bimanual_correlations.cpp
  fig_bimanual_pose_gaussian.cpp
  fig_bimanual_reproduction.cpp
  pose_snapshots.cpp
  bimanual_new_location.cpp
  fig_tracking.cpp
  fig_spd.cpp
)
target_include_directories(riemlab_figures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_figures PUBLIC riemlab_engine riemlab_render riemlab_scenes PRIVATE riemlab_warnings)
riemlab_use_pch(riemlab_figures engine)
riemlab_unity(riemlab_figures)
