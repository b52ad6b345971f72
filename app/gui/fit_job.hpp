// A refit of the explorer's data mode run on a thread of its own (EM, engine/learn/fit.hpp), so
// that the window keeps drawing while it runs: the window loop polls it each frame and shows its
// progress (the K being fitted, EM's step, the average log-likelihood). Destroying a job that is
// still running stops it at its next EM step.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/learn/fit.hpp"

namespace riemlab::gui {

class FitJob {
 public:
  struct Progress {
    int k = 0, step = 0, max_steps = 0;
    double average_log_likelihood = 0.0;
  };

  // Starts at once: a GMM of `data` (all of it), or with `frames` (one list per demonstration) a
  // TP-GMM, one GMM per frame (Sec. III-D).
  FitJob(learn::DemonstrationSet data, learn::DemonstrationFrames frames, learn::FitOptions options);
  ~FitJob();
  FitJob(const FitJob&) = delete;
  FitJob& operator=(const FitJob&) = delete;

  bool done() const { return done_.load(); }
  Progress progress() const;
  void wait();
  // Once done: the fits (one per frame), or the fit's error rethrown.
  std::vector<learn::FitResult> take();

 private:
  struct Cancelled {};
  void run(const learn::DemonstrationSet& data, const learn::DemonstrationFrames& frames,
           const learn::FitOptions& options);

  mutable std::mutex mutex_;
  Progress progress_;
  std::vector<learn::FitResult> result_;
  std::exception_ptr error_;
  std::atomic<bool> cancel_{false}, done_{false};
  std::thread thread_;
};

}  // namespace riemlab::gui
