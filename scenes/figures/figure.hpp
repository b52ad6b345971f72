// A figure of the paper, as data: one or more panels (each a render::Scene, drawn side by side
// into one image), the numbers the picture shows, as JSON, so that a reader can hold the picture
// against the numbers, and the convergence of every iterative operation run to build it. Each
// figure is built by one pure function from its typed parameters (figure_parameters.hpp), read
// from its configuration (a scene file of kind "figure", assets/figures/NAME.json;
// docs/scene-format.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

// The iterations of one kind of iterative operation in a figure (Sec. II-B: "We observed fast
// convergence in our experiments for MLE, Conditioning, Product, and GMR (typically 2-5
// iterations)"): one entry per run of the operation.
struct ConvergenceRecord {
  std::string operation;        // "MLE", "conditioning", "product", "GMR", "EM"
  std::string what;             // what was computed, e.g. "the product of the two Gaussians"
  std::vector<int> iterations;  // per run: Gauss-Newton iterations (EM: M steps)
  std::vector<int> iterations_to_loose;  // per run: the iterations until |Delta| < 1e-6 (empty: EM)
  int converged = 0;            // runs that converged
  std::string note;             // where and why this differs from 2-5 iterations ("" if it does not)
};

struct Figure {
  std::string name;                   // "fig3a"
  std::vector<render::Scene> panels;  // left to right (then row by row), each an equal share
  // Panels per row: 0 puts them all side by side in one row (the paper's figures); otherwise
  // they fill rows of `columns` from the top (riemlab show's grid), each row an equal share of
  // the height. design_height is then the whole grid's (rows x 1024).
  int columns = 0;
  json::Value numbers;                // what the picture shows (means, covariances, reports, ...)
  double aspect = 1.0;                // width / height of the picture at its default size
  // Its height at the default size, in design pixels (the sizes in the panels are designed for
  // it): 1024, more for the convergence table, which grows with its rows and notes.
  double design_height = 1024.0;
  std::vector<ConvergenceRecord> convergence;
  // The panels build_figure frames into their free areas once the builder is done (framing.hpp's
  // frame_panels; with same_area their areas share one vertical extent), if any.
  struct Framing {
    std::vector<int> panels;
    bool same_area = true;
  };
  std::optional<Framing> framing;
};

}  // namespace riemlab::figures
