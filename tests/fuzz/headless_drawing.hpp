// What the renderer makes of a scene on the CPU before any GL call, built without a GL context:
// the flat batches of lines and markers (render::FlatBatch, as Renderer::draw fills them) and the
// overlay's draw lists (render::Overlay::headless). For the fuzz targets that reach a scene.
#pragma once

#include <cstddef>
#include <string>

#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::fuzz {

struct HeadlessDrawing {
  std::size_t flat_vertices = 0;     // triangles' vertices of lines, markers, plane fills
  std::size_t overlay_vertices = 0;  // Dear ImGui's vertices of labels, colour bar, charts
  std::string summary() const;
};

// Makes what the first drawing would make once per process (the overlay's fonts, the sphere mesh
// of the heatmap's automatic range), so that no single input pays for it: the fuzzers call it
// from LLVMFuzzerInitialize.
void warm_up();

// Builds both, and breaks a promise (broken_promise) for a vertex that is not finite or an
// overlay index that points past its vertices.
HeadlessDrawing draw_headless(const render::Scene& scene, const render::Viewport& viewport);

}  // namespace riemlab::fuzz
