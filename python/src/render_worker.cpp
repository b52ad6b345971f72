#include "python/src/render_worker.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <future>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <utility>

namespace riemlab::python {
namespace {

// The renderer keeps one framebuffer per picture size it has drawn (a 4x multisampled 1024x1024
// one is ~32 MB); past this many sizes it is rebuilt, which frees them.
constexpr std::size_t kMaxSizes = 4;

class RenderThread {
 public:
  void run(const std::function<void(figures::FigureRenderer&)>& job, int width, int height) {
    std::packaged_task<void()> task([this, &job, width, height] {
      if (!sizes_.count({width, height}) && sizes_.size() >= kMaxSizes) {
        renderer_.reset();
        sizes_.clear();
      }
      if (!renderer_) renderer_ = std::make_unique<figures::FigureRenderer>();
      sizes_.insert({width, height});
      job(*renderer_);
    });
    std::future<void> done = task.get_future();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!thread_.joinable()) {
        stopping_ = false;
        thread_ = std::thread([this] { loop(); });
      }
      queue_.push_back(std::move(task));
    }
    wake_.notify_one();
    done.get();
  }

  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!thread_.joinable()) return;
      stopping_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

 private:
  void loop() {
    for (;;) {
      std::packaged_task<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) break;  // stopping, nothing left
        task = std::move(queue_.front());
        queue_.pop_front();
      }
      task();
    }
    renderer_.reset();  // GL torn down in the thread that made it
    sizes_.clear();
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> queue_;
  bool stopping_ = false;
  std::thread thread_;
  // Used only on the render thread.
  std::unique_ptr<figures::FigureRenderer> renderer_;
  std::set<std::pair<int, int>> sizes_;
};

// Never destroyed: a std::thread still running at exit must not be destroyed (atexit stops it).
RenderThread& render_thread() {
  static RenderThread* thread = new RenderThread;
  return *thread;
}

}  // namespace

void run_on_render_thread(const std::function<void(figures::FigureRenderer&)>& job, int width,
                          int height) {
  render_thread().run(job, width, height);
}

void stop_render_thread() { render_thread().stop(); }

}  // namespace riemlab::python
