// What the bimanual figures (Sec. IV: Figs. 6, 7, 8a, 8b) share: reading the demonstrations a
// scene file names, fitting the pose Gaussian, a flat 2-D canvas for the charts (Figs. 7, 8b), and
// the boxplot figure itself, which `riemlab crossval --boxplot` draws from its own results.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenes/figures/canvas.hpp"
#include "scenes/figures/figure.hpp"
#include "scenes/figures/figure_parameters.hpp"
#include "engine/bimanual/bimanual.hpp"
#include "engine/bimanual/crossval.hpp"
#include "engine/typed/gaussian.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

struct BimanualData {
  std::string path;  // the file read (absolute or as given)
  std::vector<bimanual::Demonstration> demonstrations;
};

// The demonstrations of parameters["data"]: a CSV path (docs/bimanual.md), relative to the source
// tree's root unless absolute; without it, the bundled assets/bimanual/pouring.csv. Throws
// json::TypeError naming "parameters.data" and the path for a missing or malformed file. Shared:
// the figures' parameters hold it (their copies too), so that a rebuild does not read it again.
std::shared_ptr<const BimanualData> read_bimanual_data(const json::Value& parameters);

// The MLE Gaussian on B = R^3 x S^3 x R^3 x S^3 (eq. 7) of every pose of the demonstrations
// except the one with id `excluded` (-1: none), with the report of its Gauss-Newton loop. Throws
// DataError if nothing is left.
Estimate<bimanual::Bimanual> fit_bimanual_model(const std::vector<bimanual::Demonstration>& demos,
                                                int excluded = -1);

// What a fit on B was of, for the convergence table: "the Gaussian on ℬ of the other 17
// demonstrations" (one left out) or "... of all 18 demonstrations"; "... of all 1,800 poses".
std::string fitted_demonstrations(const BimanualData& data, bool one_left_out);
std::string fitted_poses(const BimanualData& data);

// Why the MLE on B takes more than 2-5 Gauss-Newton iterations (the convergence table's note).
inline constexpr const char* kBimanualMleNote =
    "the MLE on ℬ is the fixed-point iteration of the weighted mean (Table II row 1): it converges linearly, "
    "the poses being spread over the locations and along the hands' motion, so 6–7 steps to 10⁻¹⁰, 4–5 to 10⁻⁶";

// Fig. 7 drawn from a cross-validation already run on the data at `data_path`; the second reads
// the header from Fig. 7's configuration (read_header).
Figure boxplot_figure(const FigureHeader& header, const bimanual::CrossvalResult& result,
                      const std::string& data_path);
Figure boxplot_figure(const json::Value& config, const bimanual::CrossvalResult& result,
                      const std::string& data_path);

}  // namespace riemlab::figures
