#include "render/overlay.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/colormap.hpp"
#include "render/label_layout.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {
namespace {

constexpr float kFontSizes[3] = {16.0f, 24.0f, 36.0f};
// The font file and its code points are shared with the layout's metrics (text_metrics.hpp).
static_assert(sizeof(ImWchar) == sizeof(kGlyphRanges[0]), "ImWchar is 16 bits in Debian's ImGui");

ImU32 to_u32(const Color& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3])); }
ImU32 to_u32(const Eigen::Vector3f& c) { return to_u32(Color(c[0], c[1], c[2], 1.0f)); }

// Keeps the caller's ImGui context and GL table, restores them when the overlay is done.
class ContextSwitch {
 public:
  ContextSwitch(ImGuiContext* context, const GlFunctions& gl)
      : previous_(ImGui::GetCurrentContext()), previous_gl_(imgui_gl) {
    ImGui::SetCurrentContext(context);
    imgui_gl = &gl;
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

std::string format_value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

Overlay::Overlay(const GlFunctions& gl) : gl_(gl) {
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
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
      ImGui::DestroyContext(context_);
      context_ = nullptr;
      ImGui::SetCurrentContext(previous);
      throw std::runtime_error("Dear ImGui: the OpenGL3 backend failed to initialise");
    }
  }
  // ContextSwitch restored `previous`; CreateContext may have made ours current if none was.
  if (previous == nullptr) ImGui::SetCurrentContext(nullptr);
}

Overlay::~Overlay() {
  if (context_ == nullptr) return;
  {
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
  ImFont* font = font_for(size);
  const ImVec2 extent = font->CalcTextSizeA(size, 1e9f, 0.0f, s);
  list.AddText(font, size, ImVec2(std::round(x - align_x * extent.x), std::round(y - align_y * extent.y)),
               to_u32(color), s);
}

void Overlay::draw(const Scene& scene, const Camera& camera, const Viewport& viewport) {
  const ContextSwitch use(context_, gl_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImDrawList& list = *ImGui::GetForegroundDrawList();
  for (const Chart& chart : scene.charts) draw_chart(list, chart);
  if (scene.sphere.visible && scene.sphere.heatmap && scene.sphere.heatmap->colorbar) {
    draw_colorbar(list, *scene.sphere.heatmap, viewport);
  }
  const std::vector<PlacedLabel> placed = layout_labels(scene, camera, viewport);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) draw_label(list, scene.labels[i], placed[i]);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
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

void Overlay::draw_colorbar(ImDrawList& list, const Heatmap& heatmap,
                            const Viewport& viewport) const {
  const float h = static_cast<float>(viewport.height), w = static_cast<float>(viewport.width);
  const float font = std::clamp(h / 48.0f, 12.0f, 28.0f);
  const float bar_w = std::max(12.0f, font * 1.1f);
  const float top = 0.18f * h, bottom = 0.82f * h;
  const float right_margin = font * 4.5f;
  const float x0 = w - right_margin - bar_w, x1 = w - right_margin;
  const int strips = 64;
  for (int i = 0; i < strips; ++i) {
    const float t_top = 1.0f - static_cast<float>(i) / strips;
    const float t_bottom = 1.0f - static_cast<float>(i + 1) / strips;
    const float y0 = top + (bottom - top) * i / strips, y1 = top + (bottom - top) * (i + 1) / strips;
    const ImU32 c_top = to_u32(colormap(heatmap.colormap, t_top));
    const ImU32 c_bottom = to_u32(colormap(heatmap.colormap, t_bottom));
    list.AddRectFilledMultiColor(ImVec2(x0, y0), ImVec2(x1, y1 + 0.5f), c_top, c_top, c_bottom,
                                 c_bottom);
  }
  const Color ink = rgba(0.1f, 0.1f, 0.1f);
  list.AddRect(ImVec2(x0, top), ImVec2(x1, bottom), to_u32(ink), 0.0f, 0, 1.0f);
  const int ticks = 5;
  for (int i = 0; i < ticks; ++i) {
    const float t = static_cast<float>(i) / (ticks - 1);
    const float y = bottom - t * (bottom - top);
    const double value = heatmap.low + t * (static_cast<double>(heatmap.high) - heatmap.low);
    list.AddLine(ImVec2(x1, y), ImVec2(x1 + font * 0.35f, y), to_u32(ink), 1.0f);
    text(list, font, x1 + font * 0.5f, y, ink, format_value(value).c_str(), 0.0f, 0.5f);
  }
  if (!heatmap.colorbar_label.empty()) {
    text(list, font, 0.5f * (x0 + x1), top - font * 0.6f, ink, heatmap.colorbar_label.c_str(), 0.5f,
         1.0f);
  }
}

void Overlay::draw_chart(ImDrawList& list, const Chart& chart) const {
  const float fs = chart.font_size;
  const ImVec2 c0(chart.origin.x(), chart.origin.y());
  const ImVec2 c1(chart.origin.x() + chart.size.x(), chart.origin.y() + chart.size.y());
  if (chart.background.w() > 0.0f) list.AddRectFilled(c0, c1, to_u32(chart.background));
  if (!chart.title.empty()) {
    text(list, fs * 1.1f, 0.5f * (c0.x + c1.x), c0.y + 4.0f, chart.axis_color, chart.title.c_str(),
         0.5f, 0.0f);
  }
  if (chart.matrix) {
    draw_matrix(list, chart, *chart.matrix);
    return;
  }
  // Plot area inside the chart rectangle.
  const float left = c0.x + fs * 4.0f, right = c1.x - fs * 1.0f;
  const float top = c0.y + fs * (chart.title.empty() ? 1.0f : 2.4f), bottom = c1.y - fs * 3.2f;
  if (right <= left || bottom <= top) return;
  const float xr0 = chart.x_range.x(), xr1 = chart.x_range.y();
  const float yr0 = chart.y_range.x(), yr1 = chart.y_range.y();
  const auto px = [&](float x) { return left + (x - xr0) / (xr1 - xr0) * (right - left); };
  const auto py = [&](float y) { return bottom - (y - yr0) / (yr1 - yr0) * (bottom - top); };
  const ImU32 ink = to_u32(chart.axis_color);
  const ImU32 grid = to_u32(rgba(0.85f, 0.85f, 0.85f));
  // Ticks and grid.
  for (int i = 0; i < chart.y_ticks && chart.y_ticks > 1; ++i) {
    const float v = yr0 + (yr1 - yr0) * i / (chart.y_ticks - 1);
    const float y = py(v);
    list.AddLine(ImVec2(left, y), ImVec2(right, y), grid, 1.0f);
    list.AddLine(ImVec2(left - 5.0f, y), ImVec2(left, y), ink, 1.0f);
    text(list, fs, left - 8.0f, y, chart.axis_color, format_value(v).c_str(), 1.0f, 0.5f);
  }
  if (!chart.x_tick_labels.empty()) {
    for (std::size_t i = 0; i < chart.x_tick_labels.size(); ++i) {
      const float x = px(static_cast<float>(i + 1));
      list.AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 5.0f), ink, 1.0f);
      text(list, fs, x, bottom + 8.0f, chart.axis_color, chart.x_tick_labels[i].c_str(), 0.5f, 0.0f);
    }
  } else {
    for (int i = 0; i < chart.x_ticks && chart.x_ticks > 1; ++i) {
      const float v = xr0 + (xr1 - xr0) * i / (chart.x_ticks - 1);
      const float x = px(v);
      list.AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 5.0f), ink, 1.0f);
      text(list, fs, x, bottom + 8.0f, chart.axis_color, format_value(v).c_str(), 0.5f, 0.0f);
    }
  }
  list.AddLine(ImVec2(left, bottom), ImVec2(right, bottom), ink, 1.5f);
  list.AddLine(ImVec2(left, top), ImVec2(left, bottom), ink, 1.5f);
  if (!chart.x_label.empty()) {
    text(list, fs, 0.5f * (left + right), bottom + fs * 1.8f, chart.axis_color,
         chart.x_label.c_str(), 0.5f, 0.0f);
  }
  if (!chart.y_label.empty()) {
    text(list, fs, left, top - 4.0f, chart.axis_color, chart.y_label.c_str(), 0.5f, 1.0f);
  }
  list.PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  for (const ChartBox& box : chart.boxes) {
    const float x0 = px(box.x - box.half_width), x1 = px(box.x + box.half_width), xm = px(box.x);
    const ImU32 stroke = to_u32(box.stroke);
    list.AddLine(ImVec2(xm, py(box.whisker_low)), ImVec2(xm, py(box.q1)), stroke, 1.2f);
    list.AddLine(ImVec2(xm, py(box.q3)), ImVec2(xm, py(box.whisker_high)), stroke, 1.2f);
    const float cap = 0.25f * (x1 - x0);
    list.AddLine(ImVec2(xm - cap, py(box.whisker_low)), ImVec2(xm + cap, py(box.whisker_low)), stroke, 1.2f);
    list.AddLine(ImVec2(xm - cap, py(box.whisker_high)), ImVec2(xm + cap, py(box.whisker_high)), stroke, 1.2f);
    list.AddRectFilled(ImVec2(x0, py(box.q3)), ImVec2(x1, py(box.q1)), to_u32(box.fill));
    list.AddRect(ImVec2(x0, py(box.q3)), ImVec2(x1, py(box.q1)), stroke, 0.0f, 0, 1.2f);
    list.AddLine(ImVec2(x0, py(box.median)), ImVec2(x1, py(box.median)), stroke, 2.5f);
    for (float o : box.outliers) list.AddCircle(ImVec2(xm, py(o)), 3.0f, stroke, 12, 1.0f);
  }
  for (const ChartLine& line : chart.lines) {
    std::vector<ImVec2> points;
    points.reserve(line.points.size());
    for (const Eigen::Vector2f& p : line.points) points.emplace_back(px(p.x()), py(p.y()));
    if (points.size() >= 2) {
      list.AddPolyline(points.data(), static_cast<int>(points.size()), to_u32(line.color), 0,
                       line.width);
    }
  }
  list.PopClipRect();
}

void Overlay::draw_matrix(ImDrawList& list, const Chart& chart, const ChartMatrix& m) const {
  if (m.rows <= 0 || m.cols <= 0 || m.values.size() != static_cast<std::size_t>(m.rows) * m.cols) {
    return;
  }
  const float fs = chart.font_size;
  const float label_w = m.row_labels.empty() ? 4.0f : fs * 3.0f;
  const float label_h = m.col_labels.empty() ? 4.0f : fs * 1.6f;
  const float left = chart.origin.x() + label_w;
  const float top = chart.origin.y() + (chart.title.empty() ? 4.0f : fs * 2.0f) + label_h;
  const float right = chart.origin.x() + chart.size.x() - 4.0f;
  const float bottom = chart.origin.y() + chart.size.y() - 4.0f;
  const float cw = (right - left) / m.cols, ch = (bottom - top) / m.rows;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const float v = m.values[static_cast<std::size_t>(r) * m.cols + c];
      const float t = (v - m.low) / (m.high - m.low);
      const ImVec2 a(left + c * cw, top + r * ch), b(left + (c + 1) * cw, top + (r + 1) * ch);
      list.AddRectFilled(a, b, to_u32(colormap(m.colormap, t)));
      if (m.show_values) {
        text(list, std::min(fs, 0.45f * ch), 0.5f * (a.x + b.x), 0.5f * (a.y + b.y),
             rgba(0.0f, 0.0f, 0.0f), format_value(v).c_str(), 0.5f, 0.5f);
      }
    }
  }
  list.AddRect(ImVec2(left, top), ImVec2(right, bottom), to_u32(chart.axis_color), 0.0f, 0, 1.0f);
  for (std::size_t r = 0; r < m.row_labels.size() && r < static_cast<std::size_t>(m.rows); ++r) {
    text(list, fs, left - 4.0f, top + (r + 0.5f) * ch, chart.axis_color, m.row_labels[r].c_str(),
         1.0f, 0.5f);
  }
  for (std::size_t c = 0; c < m.col_labels.size() && c < static_cast<std::size_t>(m.cols); ++c) {
    text(list, fs, left + (c + 0.5f) * cw, top - 4.0f, chart.axis_color, m.col_labels[c].c_str(),
         0.5f, 1.0f);
  }
}

}  // namespace riemlab::render
