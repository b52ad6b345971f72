// The overlay object: its ImGui context and fonts, its text, and each frame's draw lists: the
// charts (chart_overlay.cpp), the heatmap's colour bar, the labels where label_layout puts them.
#include "render/overlay.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "render/colorbar_layout.hpp"
#include "render/colormap.hpp"
#include "render/label_layout.hpp"
#include "render/overlay_detail.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {
namespace {

constexpr float kFontSizes[3] = {16.0f, 24.0f, 36.0f};
// The font file and its code points are shared with the layout's metrics (text_metrics.hpp).
static_assert(sizeof(ImWchar) == sizeof(kGlyphRanges[0]), "ImWchar is 16 bits in Debian's ImGui");

using detail::to_u32;

// Keeps the caller's ImGui context and GL table, restores them when the overlay is done.
class ContextSwitch {
 public:
  ContextSwitch(ImGuiContext* context, const GlFunctions* gl)
      : previous_(ImGui::GetCurrentContext()), previous_gl_(imgui_gl) {
    ImGui::SetCurrentContext(context);
    if (gl != nullptr) imgui_gl = gl;
  }
  ~ContextSwitch() {
    ImGui::SetCurrentContext(previous_);
    imgui_gl = previous_gl_;
  }
  ContextSwitch(const ContextSwitch&) = delete;
  ContextSwitch& operator=(const ContextSwitch&) = delete;

 private:
  ImGuiContext* previous_;
  const GlFunctions* previous_gl_;
};

// A text cut to at most kMaxTextBytes bytes, at a UTF-8 character boundary.
std::string_view bounded_text(const char* s) {
  std::string_view text(s);
  if (text.size() <= static_cast<std::size_t>(kMaxTextBytes)) return text;
  std::size_t end = static_cast<std::size_t>(kMaxTextBytes);
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

}  // namespace

Overlay Overlay::headless() {
  Overlay overlay;
  overlay.init_fonts();
  const ContextSwitch use(overlay.context_, nullptr);
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Build();  // what the GL backend does on its first frame
  // As the GL3 backend: large draw lists are split by vertex offsets.
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  return overlay;
}

Overlay::Overlay(Overlay&& other) noexcept
    : gl_(other.gl_), context_(std::exchange(other.context_, nullptr)) {
  for (int i = 0; i < 3; ++i) fonts_[i] = other.fonts_[i];
}

void Overlay::init_fonts() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  {
    const ContextSwitch use(context_, gl_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    const std::string& font_file = overlay_font_file();
    for (int i = 0; i < 3; ++i) {
      if (!font_file.empty()) {
        fonts_[i] = io.Fonts->AddFontFromFileTTF(font_file.c_str(), kFontSizes[i], nullptr,
                                                 reinterpret_cast<const ImWchar*>(kGlyphRanges));
      } else {
        ImFontConfig config;
        config.SizePixels = kFontSizes[i];
        fonts_[i] = io.Fonts->AddFontDefault(&config);
      }
    }
  }
  // ContextSwitch restored `previous`; CreateContext may have made ours current if none was.
  if (previous == nullptr) ImGui::SetCurrentContext(nullptr);
}

Overlay::Overlay(const GlFunctions& gl) : gl_(&gl) {
  init_fonts();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  {
    const ContextSwitch use(context_, gl_);
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
      ImGui::DestroyContext(context_);
      context_ = nullptr;
      ImGui::SetCurrentContext(previous);
      throw std::runtime_error("Dear ImGui: the OpenGL3 backend failed to initialise");
    }
  }
}

Overlay::~Overlay() {
  if (context_ == nullptr) return;
  if (gl_ != nullptr) {
    const ContextSwitch use(context_, gl_);
    ImGui_ImplOpenGL3_Shutdown();
  }
  ImGui::DestroyContext(context_);
}

bool Overlay::needed(const Scene& scene) {
  const bool colorbar = scene.sphere.visible && scene.sphere.heatmap.has_value() &&
                        scene.sphere.heatmap->colorbar;
  return colorbar || !scene.labels.empty() || !scene.charts.empty();
}

ImFont* Overlay::font_for(float size) const {
  for (int i = 0; i < 3; ++i) {
    if (size <= kFontSizes[i] * 1.05f) return fonts_[i];
  }
  return fonts_[2];
}

void Overlay::text(ImDrawList& list, float size, float x, float y, const Color& color,
                   const char* s, float align_x, float align_y) const {
  if (!(std::abs(x) <= kMaxPixelCoordinate && std::abs(y) <= kMaxPixelCoordinate && size > 0.0f)) return;
  size = std::min(size, static_cast<float>(kMaxFontSize));
  ImFont* font = font_for(size);
  const std::string_view t = bounded_text(s);
  const ImVec2 extent = font->CalcTextSizeA(size, 1e9f, 0.0f, t.data(), t.data() + t.size());
  list.AddText(font, size, ImVec2(std::round(x - align_x * extent.x), std::round(y - align_y * extent.y)),
               to_u32(color), t.data(), t.data() + t.size());
}

float Overlay::text_width(float size, const char* s) const {
  const std::string_view t = bounded_text(s);
  return font_for(size)->CalcTextSizeA(size, 1e9f, 0.0f, t.data(), t.data() + t.size()).x;
}

void Overlay::draw(const Scene& scene, const Camera& camera, const Viewport& viewport) {
  if (gl_ == nullptr) throw std::logic_error("Overlay::draw: a headless overlay draws nothing");
  const ImDrawData& lists = draw_lists(scene, camera, viewport);
  const ContextSwitch use(context_, gl_);
  ImGui_ImplOpenGL3_RenderDrawData(const_cast<ImDrawData*>(&lists));
}

const ImDrawData& Overlay::draw_lists(const Scene& scene, const Camera& camera,
                                      const Viewport& viewport) {
  const ContextSwitch use(context_, gl_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = 1.0f / 60.0f;
  if (gl_ != nullptr) ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImDrawList& list = *ImGui::GetForegroundDrawList();
  for (const Chart& chart : scene.charts) draw_chart(list, chart);
  draw_colorbar(list, scene, viewport);
  const std::vector<PlacedLabel> placed = layout_labels(scene, camera, viewport);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) draw_label(list, scene.labels[i], placed[i]);
  ImGui::Render();
  return *ImGui::GetDrawData();
}

void Overlay::draw_label(ImDrawList& list, const Label& label, const PlacedLabel& placed) const {
  if (!placed.shown) return;
  if (placed.leader) {
    Color thin = label.color;
    thin.w() *= 0.7f;
    list.AddLine(ImVec2(placed.leader->first.x(), placed.leader->first.y()),
                 ImVec2(placed.leader->second.x(), placed.leader->second.y()), to_u32(thin),
                 std::max(1.0f, 0.06f * label.size));
  }
  // The runs (main line, sub- and superscripts) where the layout put them, over their halo.
  if (label.halo.w() > 0.0f) {
    const float d = std::max(1.0f, 0.07f * label.size);
    for (int k = 0; k < 8; ++k) {
      const float a = 0.25f * 3.14159265f * static_cast<float>(k);
      for (const PlacedRun& run : placed.text.runs)
        text(list, run.size, placed.origin.x() + run.x + d * std::cos(a), placed.origin.y() + run.y + d * std::sin(a),
             label.halo, run.text.c_str(), 0.0f, 0.0f);
    }
  }
  for (const PlacedRun& run : placed.text.runs) {
    text(list, run.size, placed.origin.x() + run.x, placed.origin.y() + run.y, label.color,
         run.text.c_str(), 0.0f, 0.0f);
  }
}

void Overlay::draw_colorbar(ImDrawList& list, const Scene& scene, const Viewport& viewport) const {
  const std::optional<ColorbarLayout> c = colorbar_layout(scene, viewport);
  if (!c) return;
  const Heatmap& heatmap = *scene.sphere.heatmap;
  for (const ColorbarStrip& s : c->strips) {
    const ImU32 top = to_u32(colormap(heatmap.colormap, s.t_top));
    const ImU32 bottom = to_u32(colormap(heatmap.colormap, s.t_bottom));
    list.AddRectFilledMultiColor(ImVec2(c->x0, s.y0), ImVec2(c->x1, s.y1), top, top, bottom, bottom);
  }
  const Color ink = c->ink;
  list.AddRect(ImVec2(c->x0, c->top), ImVec2(c->x1, c->bottom), to_u32(ink), 0.0f, 0, 1.0f);
  for (const ColorbarTick& tick : c->ticks) {
    list.AddLine(ImVec2(c->x1, tick.y), ImVec2(c->tick_end, tick.y), to_u32(ink), 1.0f);
    text(list, c->font, c->text_x, tick.y, ink, tick.text.c_str(), 0.0f, 0.5f);
  }
  if (!heatmap.colorbar_label.empty())
    text(list, c->font, c->title_x, c->title_bottom, ink, heatmap.colorbar_label.c_str(), 0.5f, 1.0f);
}

}  // namespace riemlab::render
