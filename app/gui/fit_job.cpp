// The explorer's background refit (fit_job.hpp).
#include "app/gui/fit_job.hpp"

#include <utility>

namespace riemlab::gui {

FitJob::FitJob(learn::DemonstrationSet data, learn::DemonstrationFrames frames, learn::FitOptions options) {
  progress_.k = options.k_min;
  progress_.max_steps = options.em.max_steps;
  thread_ = std::thread([this, data = std::move(data), frames = std::move(frames), options]() {
    run(data, frames, options);
  });
}

FitJob::~FitJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

void FitJob::run(const learn::DemonstrationSet& data, const learn::DemonstrationFrames& frames,
                 const learn::FitOptions& options) {
  const learn::FitProgress progress = [this](int k, int step, double average) {
    if (cancel_) throw Cancelled{};
    const std::lock_guard lock(mutex_);
    progress_.k = k;
    progress_.step = step;
    progress_.average_log_likelihood = average;
  };
  std::vector<learn::FitResult> result;
  std::exception_ptr error;
  try {
    if (frames.empty()) result.push_back(learn::fit_gmm(data.manifold, data.all_points(), options, progress));
    else result = learn::fit_tpgmm(data, frames, options, progress);
  } catch (const Cancelled&) {
    // Destroyed while running: nobody takes the result.
  } catch (...) {
    error = std::current_exception();
  }
  {
    const std::lock_guard lock(mutex_);
    result_ = std::move(result);
    error_ = error;
  }
  done_ = true;
}

FitJob::Progress FitJob::progress() const {
  const std::lock_guard lock(mutex_);
  return progress_;
}

void FitJob::wait() {
  if (thread_.joinable()) thread_.join();
}

std::vector<learn::FitResult> FitJob::take() {
  wait();
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  return std::move(result_);
}

}  // namespace riemlab::gui
