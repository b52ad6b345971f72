// A persistent pool of worker threads for the batch functions (manifold/batch.hpp).
//
// Starting a std::thread costs tens of microseconds, as long as a 100,000-point batch takes with
// the vectorised kernels; the workers are therefore started once (on first use) and then woken
// for each batch. A batch is cut into tasks (contiguous index ranges) that the calling thread and
// the woken workers take from a shared counter, so a worker that the OS schedules late (on a
// shared machine the other core is often busy) only takes fewer tasks: the caller never waits for
// a worker that has not started, and a slow core slows the batch down at most by one task.
//
// Results do not depend on the number of threads: every task writes its own outputs. When tasks
// throw, the exception of the lowest task is rethrown after all have finished, i.e. the one a
// sequential loop would raise first (tasks are processed in index order within each task).
// Calls from inside a task, or while another thread is running a batch, run sequentially.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace riemlab::parallel {

using TaskFunction = void (*)(void* context, std::size_t task);

// Runs task(context, t) for every t in [0, tasks) on up to `threads` threads (the calling thread
// included); returns when all tasks are done. threads <= 1 runs them in order in the caller.
void run_tasks(std::size_t tasks, int threads, TaskFunction task, void* context);

// The same for any callable body(std::size_t task).
template <class Body>
void for_tasks(std::size_t tasks, int threads, Body&& body) {
  using B = std::remove_reference_t<Body>;
  run_tasks(tasks, threads,
            [](void* context, std::size_t task) { (*static_cast<B*>(context))(task); },
            const_cast<void*>(static_cast<const void*>(&body)));
}

}  // namespace riemlab::parallel
