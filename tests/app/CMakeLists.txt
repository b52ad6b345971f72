# The command line shared by every `riemlab` subcommand (app/cli/), in-process and through the
# binary (exit codes and messages).
riemlab_add_test(cli_test test_cli_arguments.cpp test_cli_commands.cpp LABELS app)
target_compile_definitions(cli_test PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(cli_test riemlab)
