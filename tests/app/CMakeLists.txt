# The command line shared by every `riemlab` subcommand (app/cli/), in-process and through the
# binary (exit codes and messages).
riemlab_add_test(cli_test UNITY test_cli_arguments.cpp test_cli_commands.cpp LABELS app)
target_compile_definitions(cli_test PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(cli_test riemlab)
# Every subcommand run with its defaults; files never clobbered, inputs refused before reading.
riemlab_add_test(subcommands_test test_subcommands.cpp test_output_files.cpp LIBS riemlab_render LABELS app)
target_compile_definitions(subcommands_test PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(subcommands_test riemlab)
# The messages of errors a user meets in the figures, the GUI's edits and events, the CSV reader.
riemlab_add_test(error_messages_test test_error_messages.cpp LIBS riemlab_gui LABELS app)
# A user's demonstrations end to end through the binary: demo-data, fit, reproduce.
riemlab_add_test(learn_commands_test test_learn_commands.cpp LABELS app learn)
target_compile_definitions(learn_commands_test PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(learn_commands_test riemlab)
# riemlab show through the binary: the picture inked per panel, its numbers the engine's, the
# reproduction drawn where the camera puts it, bad input named; and its layout in-process.
riemlab_add_test(show_command_test test_show_command.cpp LIBS riemlab_show riemlab_scenes riemlab_render
                 LABELS app show)
target_compile_definitions(show_command_test PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(show_command_test riemlab)
