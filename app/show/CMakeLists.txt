# The figure of `riemlab show`: a fitted model, its data and reproduction, one panel per factor,
# drawn with the figures' machinery (scenes/figures/). Used by the command and by the explorer's
# data mode (app/gui/data_model.*).
add_library(riemlab_show STATIC
  show_input.cpp
  reproduction_file.cpp
  show_layout.cpp
  show_drawn.cpp
  show_prepare.cpp
  show_notes.cpp
  chart_panel.cpp
  sphere_panel.cpp
  orientation_panel.cpp
  show_figure.cpp
)
target_include_directories(riemlab_show PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_show PUBLIC riemlab_figures riemlab_engine PRIVATE riemlab_warnings)
riemlab_use_pch(riemlab_show engine)
riemlab_unity(riemlab_show)
