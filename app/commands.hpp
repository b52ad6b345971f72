// The subcommands of the `riemlab` program. Each lives in its own cmd_*.cpp and receives the
// arguments after its name. Each returns the process exit code.
#pragma once

#include <span>
#include <string_view>

namespace riemlab::app {

using Args = std::span<const std::string_view>;

int run_demo(Args args);      // cmd_demo.cpp: headless engine demo (product, conditioning)
int run_render(Args args);    // cmd_render.cpp: render a scene file to a PNG
int run_figures(Args args);   // cmd_figures.cpp: regenerate the paper's figures
int run_gui(Args args);       // cmd_gui.cpp: the interactive explorer
int run_crossval(Args args);  // cmd_crossval.cpp: bimanual cross-validation (Fig. 7)
int run_bimanual_data(Args args);  // cmd_bimanual_data.cpp: (re)write the bimanual pouring CSV
int run_manifold(Args args);  // cmd_manifold.cpp: describe a manifold given by name
int run_fit(Args args);       // cmd_fit.cpp: fit a GMM / TP-GMM to demonstrations
int run_reproduce(Args args); // cmd_reproduce.cpp: GMR of a fitted model
int run_demo_data(Args args); // cmd_demo_data.cpp: write the synthetic reach demonstrations
int run_show(Args args);      // cmd_show.cpp: the figure of a fitted model, its data and reproduction

// Each subcommand's command line read as run_X reads it, without running anything: throws
// cli::UsageError (app/cli/arguments.hpp) where run_X would, before any work, and returns
// normally otherwise (--help included). For the tests and the command-line fuzzer (tests/fuzz).
void check_demo_arguments(Args args);
void check_render_arguments(Args args);
void check_figures_arguments(Args args);
void check_gui_arguments(Args args);
void check_crossval_arguments(Args args);
void check_bimanual_data_arguments(Args args);
void check_manifold_arguments(Args args);
void check_fit_arguments(Args args);
void check_reproduce_arguments(Args args);
void check_demo_data_arguments(Args args);
void check_show_arguments(Args args);

}  // namespace riemlab::app
