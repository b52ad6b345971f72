#include "tests/fuzz/headless_drawing.hpp"

#include <imgui.h>

#include <cmath>

#include "render/flat_batch.hpp"
#include "render/overlay.hpp"
#include "render/sphere_mesh.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {
namespace {

render::Overlay& headless_overlay() {
  static render::Overlay overlay = render::Overlay::headless();
  return overlay;
}

void check_flat(const render::FlatBatch& batch, const char* which) {
  for (const render::FlatVertex& v : batch.vertices()) {
    if (!v.clip.allFinite() || !v.color.allFinite()) {
      broken_promise(std::string("a non-finite vertex in the ") + which + " flat batch");
    }
  }
}

}  // namespace

std::string HeadlessDrawing::summary() const {
  return std::to_string(flat_vertices) + " flat vertices, " + std::to_string(overlay_vertices) +
         " overlay vertices";
}

void warm_up() {
  (void)headless_overlay();
  (void)render::cached_sphere_mesh(5);  // scenes::SphereFieldModel::range's mesh
}

HeadlessDrawing draw_headless(const render::Scene& scene, const render::Viewport& viewport) {
  HeadlessDrawing out;
  const render::Camera& camera = scene.camera;
  const float lift = static_cast<float>(camera.orthographic ? 0.01 * camera.ortho_height
                                                            : 0.004 * camera.distance);
  render::FlatBatch opaque(camera, viewport), translucent(camera, viewport);
  render::add_scene_lines(scene, lift, opaque, translucent);
  check_flat(opaque, "opaque");
  check_flat(translucent, "translucent");
  out.flat_vertices = opaque.vertices().size() + translucent.vertices().size();
  for (const render::TangentPlane& plane : scene.tangent_planes) {
    render::FlatBatch fill(camera, viewport);
    fill.add_plane_fill(plane, lift);
    check_flat(fill, "plane fill");
    out.flat_vertices += fill.vertices().size();
  }
  if (render::Overlay::needed(scene)) {
    const ImDrawData& data = headless_overlay().draw_lists(scene, camera, viewport);
    for (int l = 0; l < data.CmdListsCount; ++l) {
      const ImDrawList& list = *data.CmdLists[l];
      for (const ImDrawVert& v : list.VtxBuffer) {
        if (!std::isfinite(v.pos.x) || !std::isfinite(v.pos.y)) {
          broken_promise("a non-finite vertex in the overlay's draw lists");
        }
      }
      for (const ImDrawCmd& cmd : list.CmdBuffer) {
        for (unsigned i = 0; i < cmd.ElemCount; ++i) {
          const unsigned index = cmd.VtxOffset + list.IdxBuffer[static_cast<int>(cmd.IdxOffset + i)];
          if (index >= static_cast<unsigned>(list.VtxBuffer.Size)) {
            broken_promise("an overlay index past the vertices");
          }
        }
      }
      out.overlay_vertices += static_cast<std::size_t>(list.VtxBuffer.Size);
    }
  }
  return out;
}

}  // namespace riemlab::fuzz
