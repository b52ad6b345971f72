// The worker pool of thread_pool.hpp: one process-wide set of threads, started on first use and
// joined at exit. Workers sleep on a condition variable between batches (no spinning: the machine
// may be shared).
#include "engine/parallel/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace riemlab::parallel {
namespace {

constexpr int kMaxWorkers = 63;  // a batch uses at most 64 threads

thread_local bool t_inside_task = false;  // set on workers, and on the caller while it runs tasks

// One call of run_tasks: tasks are taken from `next` until none is left.
struct Job {
  Job(TaskFunction f, void* c, std::size_t n) : function(f), context(c), tasks(n) {}

  TaskFunction function;
  void* context;
  std::size_t tasks;
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::size_t error_task = std::numeric_limits<std::size_t>::max();
  std::exception_ptr error;

  void work() {
    for (;;) {
      const std::size_t task = next.fetch_add(1, std::memory_order_relaxed);
      if (task >= tasks) return;
      try {
        function(context, task);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (task < error_task) {
          error_task = task;
          error = std::current_exception();
        }
      }
    }
  }
};

class Pool {
 public:
  static Pool& instance() {
    static Pool pool;
    return pool;
  }

  ~Pool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& worker : workers_) worker.join();
  }

  // false when another batch is running (the caller then runs its tasks itself).
  bool run(std::size_t tasks, int threads, TaskFunction function, void* context) {
    std::unique_lock submit(submit_mutex_, std::try_to_lock);
    if (!submit.owns_lock()) return false;
    const int helpers = std::min(threads - 1, kMaxWorkers);
    start_workers(helpers);
    Job job(function, context, tasks);
    {
      const std::lock_guard lock(mutex_);
      job_ = &job;
      wanted_ = helpers;
      ++generation_;
    }
    wake_.notify_all();
    t_inside_task = true;
    job.work();
    t_inside_task = false;
    {
      // Close the job: workers that have not picked it up yet will not; wait for those that did.
      const std::lock_guard lock(mutex_);
      job_ = nullptr;
    }
    for (int busy = active_.load(); busy != 0; busy = active_.load()) active_.wait(busy);
    if (job.error) std::rethrow_exception(job.error);
    return true;
  }

 private:
  Pool() = default;

  void start_workers(int count) {
    while (static_cast<int>(workers_.size()) < count) {
      const int index = static_cast<int>(workers_.size());
      workers_.emplace_back([this, index] { worker_loop(index); });
    }
  }

  void worker_loop(int index) {
    t_inside_task = true;
    unsigned long long seen = 0;
    for (;;) {
      Job* job = nullptr;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        if (index >= wanted_ || job_ == nullptr) continue;
        job = job_;
        active_.fetch_add(1);  // under the lock: the caller cannot have closed the job
      }
      job->work();
      if (active_.fetch_sub(1) == 1) active_.notify_all();
    }
  }

  std::mutex submit_mutex_;  // one batch at a time
  std::mutex mutex_;         // guards job_, wanted_, generation_, stop_
  std::condition_variable wake_;
  std::vector<std::thread> workers_;
  Job* job_ = nullptr;
  int wanted_ = 0;
  unsigned long long generation_ = 0;
  bool stop_ = false;
  std::atomic<int> active_{0};  // workers inside the current job (a member: it outlives the job)
};

}  // namespace

void run_tasks(std::size_t tasks, int threads, TaskFunction task, void* context) {
  const int useful = static_cast<int>(std::min<std::size_t>(std::max(threads, 1), tasks));
  if (useful > 1 && !t_inside_task && Pool::instance().run(tasks, useful, task, context)) return;
  for (std::size_t t = 0; t < tasks; ++t) task(context, t);
}

}  // namespace riemlab::parallel
