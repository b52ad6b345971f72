# The `riemlab` program: subcommands dispatched from main.cpp.
add_subdirectory(scenes)
add_subdirectory(figures)
add_subdirectory(gui)
add_executable(riemlab
  main.cpp
  cmd_demo.cpp
  cmd_render.cpp
  cmd_figures.cpp
  cmd_gui.cpp
  cmd_crossval.cpp
  cmd_bimanual_data.cpp
)
target_link_libraries(riemlab PRIVATE riemlab_engine riemlab_warnings)
riemlab_use_pch(riemlab engine)
target_link_libraries(riemlab PRIVATE riemlab_figures)
target_link_libraries(riemlab PRIVATE riemlab_gui)
if(TARGET riemlab_render)
  target_link_libraries(riemlab PRIVATE riemlab_render)
  target_link_libraries(riemlab PRIVATE riemlab_scenes)
endif()
