// The paper's convergence claim, checked on the figures: "We observed fast convergence in our
// experiments for MLE, Conditioning, Product, and GMR (typically 2-5 iterations)" (Sec. II-B).
// Every figure records the iterations of each iterative operation it ran (Figure::convergence);
// `riemlab figures` writes them as convergence.json and as a table, convergence.png: per figure
// and operation, the number of runs, the least, median and most iterations, how many converged,
// the share within 2-5, the same counted to a looser |Delta| < 1e-6, and where it is not, why.
//
// Iterations are counted as the engine counts them: every Gauss-Newton step, the last being the
// one whose |Delta| falls below the tolerance (1e-10). An estimate reached exactly in one step (the
// conditioning of Fig. 9 with transport) is reported as 2: the step, and the one that confirms it.
#pragma once

#include <span>

#include "scenes/figures/figure.hpp"
#include "engine/io/json.hpp"

namespace riemlab::figures {

inline constexpr int kPaperLowIterations = 2, kPaperHighIterations = 5;

struct IterationSummary {
  int runs = 0;
  int converged = 0;
  int least = 0, most = 0;
  double median = 0.0;
  int within = 0;  // runs with 2 to 5 iterations
  // The same to the looser tolerance 1e-6 (record.iterations_to_loose; runs = 0 for EM).
  int loose_runs = 0, loose_least = 0, loose_most = 0, loose_within = 0;
  double loose_median = 0.0;
};

IterationSummary summarize(const ConvergenceRecord& record);

// {"claim", "counting", "rows": [{"figure", "operation", "what", "runs", "converged",
// "iterations": {"least", "median", "most", "histogram"}, "within_2_to_5", "iterations_to_1e-6":
// {"least", "median", "most", "within_2_to_5"}, "note"}]}.
json::Value convergence_json(std::span<const Figure> figures);

// The table as a figure (a chart on a flat canvas): one row per figure and operation, the
// iterations drawn on an axis with the band 2-5 shaded, and the notes below.
Figure convergence_figure(std::span<const Figure> figures);

}  // namespace riemlab::figures
