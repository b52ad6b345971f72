#include "app/gui/window_layers.hpp"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace riemlab::gui {

std::uint64_t draw_data_fingerprint(const ImDrawData& data) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  const auto mix = [&](std::uint64_t word) {
    h ^= word + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  };
  const auto bytes = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, c + i, 8);
      mix(word);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, c + i, n - i);
    mix(tail ^ (static_cast<std::uint64_t>(n) << 56));
  };
  bytes(&data.DisplaySize, sizeof data.DisplaySize);
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList& list = *data.CmdLists[l];
    bytes(list.VtxBuffer.Data, static_cast<std::size_t>(list.VtxBuffer.Size) * sizeof(ImDrawVert));
    bytes(list.IdxBuffer.Data, static_cast<std::size_t>(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      bytes(&cmd.ClipRect, sizeof cmd.ClipRect);
      mix(reinterpret_cast<std::uintptr_t>(cmd.TextureId));
      mix((static_cast<std::uint64_t>(cmd.ElemCount) << 32) ^ cmd.IdxOffset ^
          (static_cast<std::uint64_t>(cmd.VtxOffset) << 16) ^
          (cmd.UserCallback != nullptr ? 1ull << 63 : 0));
    }
  }
  return h;
}

bool inside_panel(const ImDrawData& data, float left) {
  for (int l = 0; l < data.CmdListsCount; ++l) {
    for (const ImDrawVert& v : data.CmdLists[l]->VtxBuffer) {
      if (v.pos.x < left) return false;
    }
  }
  return true;
}

render::Image read_window(const render::GlFunctions& gl, int width, int height) {
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * height * 4);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  render::Image image{width, height, std::vector<std::uint8_t>(bottom_up.size())};
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::copy_n(bottom_up.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                image.rgba.data() + static_cast<std::size_t>(y) * row);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

void QualityView::fit(const render::GlFunctions& gl, int width, int height) {
  if (target && target->width() == width && target->height() == height) return;
  render::TargetSpec spec{width, height};
  spec.samples = 4;
  target = std::make_unique<render::OffscreenTarget>(gl, spec);
  holds.reset();
}

void QualityView::draw(render::Renderer& renderer, const render::Scene& scene, std::uint64_t print,
                       const render::Viewport& viewport) {
  if (holds == print) return;
  target->bind();
  renderer.draw(scene, scene.camera, viewport);
  target->resolve();
  holds = print;
}

void PanelView::draw_and_copy(const render::GlFunctions& gl, ImDrawData& data,
                              std::uint64_t print, int left, int width, int height) {
  if (!target || target->width() != width || target->height() != height) {
    render::TargetSpec spec{width, height};
    spec.samples = 1;
    target = std::make_unique<render::OffscreenTarget>(gl, spec);
    holds.reset();
  }
  if (holds != print) {
    target->bind();
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    gl.ClearColor(bg.x, bg.y, bg.z, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    // ImGui draws the rectangle DisplayPos + [0, DisplaySize] into the bound framebuffer.
    const ImVec2 pos = data.DisplayPos, size = data.DisplaySize;
    data.DisplayPos = ImVec2(pos.x + static_cast<float>(left), pos.y);
    data.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    render::imgui_gl = &gl;
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    data.DisplayPos = pos;
    data.DisplaySize = size;
    holds = print;
  }
  target->blit_to(0, left, 0);
}

}  // namespace riemlab::gui
