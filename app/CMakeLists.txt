# The `riemlab` program: subcommands dispatched from main.cpp. The subcommands themselves are a
# library, so that the tests and the command-line fuzz target link the same objects the program
# has instead of compiling them again.
add_subdirectory(show)
add_subdirectory(gui)
add_library(riemlab_commands STATIC
  cmd_demo.cpp
  cmd_render.cpp
  cmd_figures.cpp
  cmd_gui.cpp
  cmd_crossval.cpp
  cmd_bimanual_data.cpp
  cmd_manifold.cpp
  cmd_fit.cpp
  cmd_reproduce.cpp
  cmd_demo_data.cpp
  cmd_show.cpp
)
target_link_libraries(riemlab_commands PUBLIC riemlab_engine riemlab_figures riemlab_show riemlab_gui PRIVATE riemlab_warnings)
riemlab_use_pch(riemlab_commands engine)
riemlab_unity(riemlab_commands)
if(TARGET riemlab_render)
  target_link_libraries(riemlab_commands PUBLIC riemlab_render riemlab_scenes)
endif()

add_executable(riemlab main.cpp)
target_link_libraries(riemlab PRIVATE riemlab_commands riemlab_warnings)
riemlab_use_pch(riemlab engine)
