// The builders of the paper's figures (one pure function each: configuration -> Figure), and the
// registry that names them. docs/figures.md says what each one shows and how it is drawn.
#pragma once

#include <span>
#include <string_view>

#include "scenes/figures/figure.hpp"

namespace riemlab::figures {

Figure build_fig1a(const json::Value& config);  // fig_maps.cpp: Exp and Log at g
Figure build_fig1b(const json::Value& config);  // fig_maps.cpp: the action A_g^h
Figure build_fig2a(const json::Value& config);  // fig_transport.cpp: bases aligned w.r.t. e
Figure build_fig2b(const json::Value& config);  // fig_transport.cpp: misalignment and transport
Figure build_fig3a(const json::Value& config);  // fig_product.cpp: product, one mode
Figure build_fig3b(const json::Value& config);  // fig_product.cpp: product, modes and a saddle
Figure build_fig4a(const json::Value& config);  // fig_task_parameters.cpp: rotation A in T_e
Figure build_fig4b(const json::Value& config);  // fig_task_parameters.cpp: then translation b
Figure build_fig5a(const json::Value& config);  // fig_tpgmm.cpp: demonstrations, GMM per frame
Figure build_fig5b(const json::Value& config);  // fig_tpgmm.cpp: frames moved
Figure build_fig5c(const json::Value& config);  // fig_tpgmm.cpp: GMR tubes and their product
Figure build_fig6(const json::Value& config);   // fig_bimanual_reproduction.cpp: demo and reproduction
Figure build_fig7(const json::Value& config);   // fig_bimanual_crossval.cpp: cross-validation boxplot
Figure build_fig8a(const json::Value& config);  // fig_bimanual_pose_gaussian.cpp: mean poses of the hands
Figure build_fig8b(const json::Value& config);  // fig_bimanual_correlations.cpp: correlation matrix
Figure build_fig9(const json::Value& config);   // fig_conditioning.cpp: conditioning +- transport
// Beyond the paper (docs/figures.md, "Beyond the paper").
Figure build_s2_tracking(const json::Value& config);  // fig_tracking.cpp: LQR tracking on S^2
Figure build_spd_gmr(const json::Value& config);      // fig_spd.cpp: GMR with an SPD(2) output

struct FigureEntry {
  std::string_view name;     // "fig3a"; also the scene file's name, assets/figures/fig3a.json
  std::string_view caption;  // what the figure shows, one line
  FigureBuilder build;
  bool beyond_paper = false;  // an extension the paper names but does not show (listed after it)
};

// Every figure the engine can reproduce, in the paper's order, then those beyond the paper.
std::span<const FigureEntry> registry();

// The entry of that name, or nullptr.
const FigureEntry* find_figure(std::string_view name);

}  // namespace riemlab::figures
