#include <array>

#include "scenes/figures/figures.hpp"

namespace riemlab::figures {
namespace {

constexpr std::array kFigures = {
    FigureEntry{"fig1a", "Exp and Log between S^2 and its tangent space at g", read_fig1a},
    FigureEntry{"fig1b", "the action A_g^h(p_g) moving a point along a geodesic", read_fig1b},
    FigureEntry{"fig2a", "tangent bases R_e^g B2 aligned with respect to e", read_fig2a},
    FigureEntry{"fig2b", "misalignment of T_g and T_h, and the parallel transport compensating it",
                read_fig2b},
    FigureEntry{"fig3a", "true log-likelihood of a product of two Gaussians beside its "
                         "single-Gaussian approximation: one mode", read_fig3a},
    FigureEntry{"fig3b", "the same with several modes and a saddle point, and where Gauss-Newton "
                         "converges from several starts", read_fig3b},
    FigureEntry{"fig4a", "task parameters: a Gaussian rotated by A in T_e", read_fig4a},
    FigureEntry{"fig4b", "task parameters: the rotated Gaussian moved to b", read_fig4b},
    FigureEntry{"fig5a", "TP-GMM toy: demonstrations on S^2 x R seen from two frames, a GMM "
                         "(K = 3) per frame", read_fig5a},
    FigureEntry{"fig5b", "TP-GMM toy: the frames and their GMMs moved to new places", read_fig5b},
    FigureEntry{"fig5c", "TP-GMM toy: GMR tubes per frame and their product (yellow)", read_fig5c},
    FigureEntry{"fig6", "bimanual pouring: a demonstration beside its reproduction, q_R from "
                        "P(q_R | x_R, q_L, x_L)", read_fig6},
    FigureEntry{"fig7", "bimanual pouring: cross-validation boxplot of the rotation error, 495 "
                        "train/validation splits", read_fig7},
    FigureEntry{"fig8a", "bimanual pouring: mean poses of the two hands, position ellipsoids and "
                         "covariance ellipses at the axis tips", read_fig8a},
    FigureEntry{"fig8b", "bimanual pouring: correlation matrix on R3 x S3 x R3 x S3, blocks used "
                         "by the reproduction outlined", read_fig8b},
    FigureEntry{"fig9", "conditioning N(x | t) on R x S^2 with and without parallel transport",
                read_fig9},
    FigureEntry{"s2_tracking", "beyond the paper: a batch LQR on S^2 tracking GMR's N(x | t) from a "
                               "start point, with and without transported precisions",
                read_s2_tracking, true},
    FigureEntry{"spd_gmr", "beyond the paper: GMR with an output on SPD(2), t -> N(S | t) drawn as "
                           "ellipses along time over the demonstrations", read_spd_gmr, true},
};

}  // namespace

std::span<const FigureEntry> registry() { return kFigures; }

const FigureEntry* find_figure(std::string_view name) {
  for (const FigureEntry& f : kFigures)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace riemlab::figures
