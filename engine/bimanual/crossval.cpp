#include "engine/bimanual/crossval.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "engine/bimanual/pose_model.hpp"

namespace riemlab::bimanual {

namespace {

constexpr std::size_t kMaxSplits = 10'000'000;

SplitResult evaluate_split(const std::vector<Demonstration>& demos, const Split& split,
                           const CrossvalOptions& options) {
  std::vector<const Demonstration*> training, validation;
  for (int i : split.training) training.push_back(&demos[i]);
  for (int i : split.validation) validation.push_back(&demos[i]);

  const Estimate<Bimanual> fit = fit_pose_model(training, options.mle);
  const RightOrientationModel model(fit.gaussian, options.condition);

  SplitResult result;
  result.mle_iterations = fit.report.iterations;
  result.mle_steps = fit.report.steps;
  double sum = 0.0;
  for (const Demonstration* d : validation) {
    for (const Pose& pose : d->poses) {
      const Estimate<S3> q_hat = model.condition(pose);
      sum += S3::log(q_hat.gaussian.mean(), right_orientation(pose)).norm();
      result.max_condition_iterations =
          std::max(result.max_condition_iterations, q_hat.report.iterations);
    }
    result.validation_samples += d->poses.size();
  }
  if (result.validation_samples == 0)
    throw DataError("cross-validation: the validation demonstrations hold no poses");
  result.error = sum / static_cast<double>(result.validation_samples);

  std::set<int> training_locations;
  for (const Demonstration* d : training) {
    result.training_ids.push_back(d->id);
    training_locations.insert(d->location);
  }
  result.disjoint_locations = true;
  for (const Demonstration* d : validation) {
    result.validation_ids.push_back(d->id);
    if (training_locations.count(d->location)) result.disjoint_locations = false;
  }
  return result;
}

}  // namespace

std::vector<Demonstration> select_crossval_demonstrations(const std::vector<Demonstration>& all,
                                                          int per_location) {
  if (per_location < 1)
    throw DataError("cross-validation: demonstrations per location must be >= 1 (got " +
                    std::to_string(per_location) + ")");
  std::map<int, std::vector<const Demonstration*>> by_location;
  for (const Demonstration& d : all) by_location[d.location].push_back(&d);
  std::vector<Demonstration> selected;
  for (const auto& [location, demos] : by_location) {
    if (static_cast<int>(demos.size()) < per_location)
      throw DataError("cross-validation: location " + std::to_string(location) + " has " +
                      std::to_string(demos.size()) + " demonstration(s), the design takes " +
                      std::to_string(per_location) + " at each location");
    for (int k = 0; k < per_location; ++k) selected.push_back(*demos[k]);
  }
  return selected;
}

std::size_t binomial(int n, int k) {
  if (n < 0 || k < 0 || k > n)
    throw DataError("binomial: C(" + std::to_string(n) + ", " + std::to_string(k) +
                    ") is not defined");
  k = std::min(k, n - k);
  std::size_t c = 1;
  for (int i = 1; i <= k; ++i) {
    // c * (n - k + i) / i is exact at every step (it is C(n - k + i, i)).
    const std::size_t factor = static_cast<std::size_t>(n - k + i);
    if (c > std::numeric_limits<std::size_t>::max() / factor)
      throw DataError("binomial: C(" + std::to_string(n) + ", " + std::to_string(k) +
                      ") overflows");
    c = c * factor / static_cast<std::size_t>(i);
  }
  return c;
}

std::vector<Split> enumerate_splits(int n, int training_size) {
  if (!(training_size > 0 && training_size < n))
    throw DataError("cross-validation: the training size must be in [1, n - 1] for n = " +
                    std::to_string(n) + " demonstrations (got " + std::to_string(training_size) +
                    ")");
  const std::size_t count = binomial(n, training_size);
  if (count > kMaxSplits)
    throw DataError("cross-validation: C(" + std::to_string(n) + ", " +
                    std::to_string(training_size) + ") = " + std::to_string(count) +
                    " splits is more than " + std::to_string(kMaxSplits));
  std::vector<Split> splits;
  splits.reserve(count);
  std::vector<int> chosen(training_size);
  for (int i = 0; i < training_size; ++i) chosen[i] = i;
  for (;;) {
    Split s;
    s.training = chosen;
    for (int i = 0, j = 0; i < n; ++i) {
      if (j < training_size && chosen[j] == i) ++j;
      else s.validation.push_back(i);
    }
    splits.push_back(std::move(s));
    // Next combination in lexicographic order: bump the rightmost index that can move.
    int pos = training_size - 1;
    while (pos >= 0 && chosen[pos] == n - training_size + pos) --pos;
    if (pos < 0) break;
    ++chosen[pos];
    for (int j = pos + 1; j < training_size; ++j) chosen[j] = chosen[j - 1] + 1;
  }
  return splits;
}

std::vector<double> CrossvalResult::errors() const {
  std::vector<double> e;
  e.reserve(splits.size());
  for (const SplitResult& s : splits) e.push_back(s.error);
  return e;
}

CrossvalResult run_crossval(const std::vector<Demonstration>& all, const CrossvalOptions& options) {
  CrossvalResult result;
  result.design = options.design;
  const std::vector<Demonstration> demos =
      select_crossval_demonstrations(all, options.design.demonstrations_per_location);
  for (const Demonstration& d : demos) {
    result.demonstration_ids.push_back(d.id);
    result.demonstration_locations.push_back(d.location);
  }
  const std::vector<Split> splits =
      enumerate_splits(static_cast<int>(demos.size()), options.design.training_size);
  result.splits.resize(splits.size());

  unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(splits.size()));
  result.threads = static_cast<int>(threads);

  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::size_t failed_split = 0;
  auto work = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= splits.size()) return;
      try {
        result.splits[i] = evaluate_split(demos, splits[i], options);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure || i < failed_split) {
          failure = std::current_exception();
          failed_split = i;
        }
        next.store(splits.size());  // stop the others early
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const Error& e) {
      throw Error("cross-validation split " + std::to_string(failed_split) + ": " + e.what());
    }
  }
  result.box = box_statistics(result.errors());
  return result;
}

}  // namespace riemlab::bimanual
