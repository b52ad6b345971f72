# The `riemlab` program: subcommands dispatched from main.cpp.
add_executable(riemlab
  main.cpp
  cmd_demo.cpp
  cmd_render.cpp
  cmd_figures.cpp
  cmd_gui.cpp
  cmd_crossval.cpp
)
target_link_libraries(riemlab PRIVATE riemlab_engine riemlab_warnings)
if(TARGET riemlab_render)
  target_link_libraries(riemlab PRIVATE riemlab_render)
endif()
