// The one thread of the module that draws: it owns the OSMesa context and the renderer
// (figures::FigureRenderer), so that GL is only ever used from one thread whatever Python thread
// asks. Started on first use; stopped (renderer destroyed in its thread, thread joined) by
// Python's atexit. The caller waits for its job with the GIL released.
#pragma once

#include <functional>

#include "scenes/figures/figure_renderer.hpp"

namespace riemlab::python {

// Runs job(renderer) on the render thread and returns when it is done; rethrows its exception.
void run_on_render_thread(const std::function<void(figures::FigureRenderer&)>& job,
                          int width, int height);

// Stops the thread (for atexit); later calls start it again.
void stop_render_thread();

}  // namespace riemlab::python
