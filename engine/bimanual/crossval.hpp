// Cross-validation of the bimanual model exactly as in Sec. IV: of the demonstrations, 2 at each
// of the 6 locations (12) are used; every way of choosing 8 of them for training leaves 4 for
// validation, C(12, 8) = 495 splits. For each split, a Gaussian on B is fitted to the training
// poses (MLE, eq. 7), and the error is (1/N) sum_i ||Log_{q_hat_i}(q_i)|| over the N validation
// samples, q_hat_i the mean of P(q_R | x_R, q_L, x_L) (eqs. 16-18) at sample i.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/bimanual/bimanual.hpp"
#include "engine/bimanual/box_statistics.hpp"
#include "engine/typed/condition.hpp"
#include "engine/typed/mle.hpp"

namespace riemlab::bimanual {

// The paper's design: 2 demonstrations per location, 8 of the 12 for training.
struct CrossvalDesign {
  int demonstrations_per_location = 2;
  int training_size = 8;
};

// The demonstrations the cross-validation uses: at each location (in increasing location), the
// first `per_location` in the order given (for the generated data: the first repetitions). Throws
// DataError naming a location that has fewer.
std::vector<Demonstration> select_crossval_demonstrations(const std::vector<Demonstration>& all,
                                                          int per_location);

// A split of n items (indices 0..n-1) into training and validation, both in increasing order.
struct Split {
  std::vector<int> training;
  std::vector<int> validation;
};

// Every choice of `training_size` of n items, in lexicographic order of the training set; the
// validation set is the complement. C(n, training_size) splits. Throws DataError unless
// 0 < training_size < n and the count fits in memory (at most 10^7 splits).
std::vector<Split> enumerate_splits(int n, int training_size);

// The binomial coefficient C(n, k) (exact for the sizes used here). Throws DataError on overflow.
std::size_t binomial(int n, int k);

struct CrossvalOptions {
  CrossvalDesign design{};
  MleOptions<Bimanual> mle{};
  ConditionOptions condition{};
  int threads = 0;  // 0: std::thread::hardware_concurrency(), capped by the number of splits
};

struct SplitResult {
  std::vector<int> training_ids;    // Demonstration::id of the training demonstrations
  std::vector<int> validation_ids;  // and of the validation ones
  double error = 0.0;               // mean ||Log_{q_hat}(q)|| over the validation samples (rad)
  std::size_t validation_samples = 0;
  bool disjoint_locations = false;  // no validation location is among the training locations
  int mle_iterations = 0;
  std::vector<double> mle_steps;    // |Delta| of each of the MLE's Gauss-Newton steps
  int max_condition_iterations = 0; // the most Gauss-Newton steps any conditioning took
};

struct CrossvalResult {
  CrossvalDesign design{};
  std::vector<int> demonstration_ids;        // the selected demonstrations, in index order
  std::vector<int> demonstration_locations;  // their locations
  std::vector<SplitResult> splits;           // in the order of enumerate_splits
  BoxStatistics box{};                       // of the splits' errors
  int threads = 1;                           // threads used

  std::vector<double> errors() const;
};

// Runs the cross-validation on `all` (selecting the demonstrations by the design first).
// Splits are distributed over threads; results do not depend on the thread count. Errors from a
// thread (ConvergenceError, CovarianceError) are rethrown, naming the split.
CrossvalResult run_crossval(const std::vector<Demonstration>& all,
                            const CrossvalOptions& options = {});

}  // namespace riemlab::bimanual
