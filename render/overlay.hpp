// The 2-D part of a scene (text labels, the heatmap's colour bar, charts), drawn with Dear ImGui's
// draw lists through its OpenGL3 backend into the bound framebuffer. The overlay owns a private
// ImGui context (and restores whichever context was current), so it works the same offscreen and
// inside the GUI's own ImGui frame.
#pragma once

#include "render/camera.hpp"
#include "render/gl_functions.hpp"
#include "render/label_layout.hpp"
#include "render/scene.hpp"

struct ImGuiContext;
struct ImFont;
struct ImDrawList;
struct ImDrawData;

namespace riemlab::render {

struct ChartMark;  // chart_layout.hpp

class Overlay {
 public:
  explicit Overlay(const GlFunctions& gl);  // needs a current context
  // Without GL: builds the same draw lists (draw_lists()) and draws nothing. For tests and the
  // fuzzers, which look at the geometry without a context.
  static Overlay headless();
  ~Overlay();
  Overlay(Overlay&& other) noexcept;
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // True if the scene has anything for the overlay to draw.
  static bool needed(const Scene& scene);

  // Builds the draw lists and draws them into the bound framebuffer (not for a headless overlay).
  void draw(const Scene& scene, const Camera& camera, const Viewport& viewport);

  // Builds the draw lists of the scene's overlay, as draw() does, without drawing them. Valid
  // until the next call.
  const ImDrawData& draw_lists(const Scene& scene, const Camera& camera, const Viewport& viewport);

 private:
  Overlay() = default;
  void init_fonts();  // makes the ImGui context and adds the fonts
  ImFont* font_for(float size) const;
  float text_width(float size, const char* text) const;
  void draw_label(ImDrawList& list, const Label& label, const PlacedLabel& placed) const;
  void draw_colorbar(ImDrawList& list, const Scene& scene, const Viewport& viewport) const;
  // A chart (chart_overlay.cpp): its layout's marks, then its boxes and lines clipped to the plot.
  void draw_chart(ImDrawList& list, const Chart& chart) const;
  void paint(ImDrawList& list, const ChartMark& mark) const;
  void paint_text(ImDrawList& list, const ChartMark& mark) const;
  void text(ImDrawList& list, float size, float x, float y, const Color& color,
            const char* text, float align_x = 0.0f, float align_y = 0.0f) const;

  const GlFunctions* gl_ = nullptr;  // nullptr: headless
  ImGuiContext* context_ = nullptr;
  ImFont* fonts_[3] = {nullptr, nullptr, nullptr};  // rasterised at kFontSizes
};

}  // namespace riemlab::render
