# Fuzz targets (libFuzzer) and the replay of what they found, one target per input a user hands
# riemlab: json, scene_file, figure_config, pouring_csv, gui_events, command_line,
# demonstrations_csv, model_file.
#
# In the normal build: fuzz_replay_TARGET, the target's entry point with a main() that replays
# files (replay_main.cpp), and one ctest test per committed regression input,
# "fuzz_regression: TARGET/FILE", which holds its outcome to FILE.expect, plus one per target
# replaying its seed corpus, "fuzz_corpus: TARGET".
#
# With -DRIEMLAB_FUZZ=ON (clang, `make fuzz`, in build-fuzz/): fuzz_TARGET, linked with
# -fsanitize=fuzzer; the sanitizers and the coverage instrumentation of every library come from
# the CMAKE_CXX_FLAGS that `make fuzz` passes.
option(RIEMLAB_FUZZ "Build the libFuzzer targets (clang; see the Makefile's fuzz target)" OFF)

add_library(riemlab_fuzz_support STATIC fuzz_target.cpp headless_drawing.cpp)
target_include_directories(riemlab_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_fuzz_support PUBLIC riemlab_render PRIVATE riemlab_warnings)

set(riemlab_fuzz_targets json scene_file figure_config pouring_csv gui_events command_line
    demonstrations_csv model_file)
set(fuzz_json_sources fuzz_json.cpp)
set(fuzz_json_libs riemlab_engine)
set(fuzz_scene_file_sources fuzz_scene_file.cpp)
set(fuzz_scene_file_libs riemlab_scenes)
set(fuzz_figure_config_sources fuzz_figure_config.cpp)
set(fuzz_figure_config_libs riemlab_figures)
set(fuzz_pouring_csv_sources fuzz_pouring_csv.cpp)
set(fuzz_pouring_csv_libs riemlab_engine)
set(fuzz_demonstrations_csv_sources fuzz_demonstrations_csv.cpp)
set(fuzz_demonstrations_csv_libs riemlab_engine)
set(fuzz_model_file_sources fuzz_model_file.cpp)
set(fuzz_model_file_libs riemlab_engine)
set(fuzz_gui_events_sources fuzz_gui_events.cpp)
set(fuzz_gui_events_libs riemlab_gui)
# The subcommands' parsers live with the commands (riemlab_commands, as the riemlab binary has them).
set(fuzz_command_line_sources fuzz_command_line.cpp)
set(fuzz_command_line_libs riemlab_commands)

# The replay driver, compiled once for all the replay binaries.
add_library(riemlab_fuzz_replay_main OBJECT replay_main.cpp)
target_include_directories(riemlab_fuzz_replay_main PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_fuzz_replay_main PRIVATE riemlab_warnings)

foreach(target IN LISTS riemlab_fuzz_targets)
  set(libs riemlab_fuzz_support ${fuzz_${target}_libs})
  if(RIEMLAB_FUZZ)
    add_executable(fuzz_${target} ${fuzz_${target}_sources})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE ${libs} riemlab_warnings)
  endif()
  add_executable(fuzz_replay_${target} ${fuzz_${target}_sources})
  target_link_libraries(fuzz_replay_${target} PRIVATE riemlab_fuzz_replay_main ${libs} riemlab_warnings)

  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(IS_DIRECTORY ${corpus})
    add_test(NAME "fuzz_corpus: ${target}" COMMAND fuzz_replay_${target} ${corpus})
    set_tests_properties("fuzz_corpus: ${target}" PROPERTIES LABELS "fuzz;sanitize")
  endif()
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  foreach(input IN LISTS regressions)
    get_filename_component(name ${input} NAME)
    if(name MATCHES "\\.expect$" OR name STREQUAL "README.md")
      continue()
    endif()
    add_test(NAME "fuzz_regression: ${target}/${name}" COMMAND fuzz_replay_${target} ${input})
    set_tests_properties("fuzz_regression: ${target}/${name}" PROPERTIES LABELS "fuzz;sanitize")
  endforeach()
endforeach()

# CI's sanitizer stage (riemlab_sanitize_ci, tests/CMakeLists.txt) replays every input above, and
# runs the CSV readers of test_bimanual and the event readers of test_gui_parts (the Makefile picks
# those test cases by tag: the rest of both binaries needs no sanitizer run).
add_dependencies(riemlab_sanitize_ci test_bimanual test_gui_parts)
foreach(target IN LISTS riemlab_fuzz_targets)
  add_dependencies(riemlab_sanitize_ci fuzz_replay_${target})
endforeach()
