// The readers of the paper's figures (configuration -> typed parameters, whose build() is the
// figure: figure_parameters.hpp), and the registry that names them. docs/figures.md says what
// each one shows and how it is drawn.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "scenes/figures/figure_parameters.hpp"

namespace riemlab::figures {

std::unique_ptr<FigureParameters> read_fig1a(const json::Value& config);  // fig_maps.cpp: Exp and Log at g
std::unique_ptr<FigureParameters> read_fig1b(const json::Value& config);  // fig_maps.cpp: the action A_g^h
std::unique_ptr<FigureParameters> read_fig2a(const json::Value& config);  // fig_transport.cpp: bases aligned w.r.t. e
std::unique_ptr<FigureParameters> read_fig2b(const json::Value& config);  // fig_transport.cpp: misalignment and transport
std::unique_ptr<FigureParameters> read_fig3a(const json::Value& config);  // fig_product.cpp: product, one mode
std::unique_ptr<FigureParameters> read_fig3b(const json::Value& config);  // fig_product.cpp: product, modes and a saddle
std::unique_ptr<FigureParameters> read_fig4a(const json::Value& config);  // fig_task_parameters.cpp: rotation A in T_e
std::unique_ptr<FigureParameters> read_fig4b(const json::Value& config);  // fig_task_parameters.cpp: then translation b
std::unique_ptr<FigureParameters> read_fig5a(const json::Value& config);  // fig_tpgmm.cpp: demonstrations, GMM per frame
std::unique_ptr<FigureParameters> read_fig5b(const json::Value& config);  // fig_tpgmm.cpp: frames moved
std::unique_ptr<FigureParameters> read_fig5c(const json::Value& config);  // fig_tpgmm.cpp: GMR tubes and their product
std::unique_ptr<FigureParameters> read_fig6(const json::Value& config);   // fig_bimanual_reproduction.cpp: demo and reproduction
std::unique_ptr<FigureParameters> read_fig7(const json::Value& config);   // fig_bimanual_crossval.cpp: cross-validation boxplot
std::unique_ptr<FigureParameters> read_fig8a(const json::Value& config);  // fig_bimanual_pose_gaussian.cpp: mean poses of the hands
std::unique_ptr<FigureParameters> read_fig8b(const json::Value& config);  // fig_bimanual_correlations.cpp: correlation matrix
std::unique_ptr<FigureParameters> read_fig9(const json::Value& config);   // fig_conditioning.cpp: conditioning +- transport
// Beyond the paper (docs/figures.md, "Beyond the paper").
std::unique_ptr<FigureParameters> read_s2_tracking(const json::Value& config);  // fig_tracking.cpp: LQR tracking on S^2
std::unique_ptr<FigureParameters> read_spd_gmr(const json::Value& config);      // fig_spd.cpp: GMR with an SPD(2) output

struct FigureEntry {
  std::string_view name;     // "fig3a"; also the scene file's name, assets/figures/fig3a.json
  std::string_view caption;  // what the figure shows, one line
  FigureReader read;         // the configuration -> its typed parameters, which build the figure
  bool beyond_paper = false;  // an extension the paper names but does not show (listed after it)
};

// Every figure the engine can reproduce, in the paper's order, then those beyond the paper.
std::span<const FigureEntry> registry();

// The entry of that name, or nullptr.
const FigureEntry* find_figure(std::string_view name);

}  // namespace riemlab::figures
