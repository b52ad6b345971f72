#include "render/overlay.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "render/colorbar_layout.hpp"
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

std::string format_value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

// A text cut to at most kMaxTextBytes bytes, at a UTF-8 character boundary.
std::string_view bounded_text(const char* s) {
  std::string_view text(s);
  if (text.size() <= static_cast<std::size_t>(kMaxTextBytes)) return text;
  std::size_t end = static_cast<std::size_t>(kMaxTextBytes);
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

// The part of segment a-b inside the rectangle [lo, hi] (Liang-Barsky), in double, so that data
// far outside a chart's axes never reach the float draw lists. False if none of it is inside.
bool clip_segment(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double p[2] = {-d[axis], d[axis]};
    const double q[2] = {a[axis] - lo[axis], hi[axis] - a[axis]};
    for (int k = 0; k < 2; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return false;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (!(t0 <= t1)) return false;
  const Eigen::Vector2d start = a + t0 * d, end = a + t1 * d;
  a = start;
  b = end;
  return true;
}

// A run of a chart line that never moves leftward (a time series) covers, within one pixel
// column, the pixels between its lowest and highest point there: it is drawn through its first,
// lowest, highest and last points in each column, in their order, so that the cost of a line
// is bounded by the chart's width in pixels, however many points it has. Returns the run as it
// is if it turns back or has no column of more than two points.
std::vector<ImVec2> column_extremes(const std::vector<ImVec2>& run) {
  bool crowded = false;
  for (std::size_t i = 1; i < run.size(); ++i) {
    if (run[i].x < run[i - 1].x) return run;  // it turns back: kept as it is
    crowded = crowded || (i >= 2 && std::floor(run[i].x) == std::floor(run[i - 2].x));
  }
  if (!crowded) return run;
  std::vector<ImVec2> out;
  std::size_t first = 0;
  while (first < run.size()) {
    const float column = std::floor(run[first].x);
    std::size_t last = first, low = first, high = first;
    while (last + 1 < run.size() && std::floor(run[last + 1].x) == column) {
      ++last;
      if (run[last].y < run[low].y) low = last;
      if (run[last].y > run[high].y) high = last;
    }
    std::size_t keep[4] = {first, std::min(low, high), std::max(low, high), last};
    for (int k = 0; k < 4; ++k) {
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(run[keep[k]]);
    }
    first = last + 1;
  }
  return out;
}

// Points per AddPolyline call: Dear ImGui 1.86 puts 5 normals per point on the stack (alloca)
// and draws one call with 16-bit indices, so a long line is drawn in pieces sharing their ends.
constexpr std::size_t kPolylinePiece = 2048;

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
  const int strips = 64;
  for (int i = 0; i < strips; ++i) {
    const float t_top = 1.0f - static_cast<float>(i) / strips;
    const float t_bottom = 1.0f - static_cast<float>(i + 1) / strips;
    const float y0 = c->top + (c->bottom - c->top) * i / strips, y1 = c->top + (c->bottom - c->top) * (i + 1) / strips;
    const ImU32 c_top = to_u32(colormap(heatmap.colormap, t_top));
    const ImU32 c_bottom = to_u32(colormap(heatmap.colormap, t_bottom));
    list.AddRectFilledMultiColor(ImVec2(c->x0, y0), ImVec2(c->x1, y1 + 0.5f), c_top, c_top, c_bottom,
                                 c_bottom);
  }
  const Color ink = rgba(0.1f, 0.1f, 0.1f);
  list.AddRect(ImVec2(c->x0, c->top), ImVec2(c->x1, c->bottom), to_u32(ink), 0.0f, 0, 1.0f);
  for (const ColorbarTick& tick : c->ticks) {
    list.AddLine(ImVec2(c->x1, tick.y), ImVec2(c->x1 + c->font * 0.35f, tick.y), to_u32(ink), 1.0f);
    text(list, c->font, c->x1 + c->font * 0.5f, tick.y, ink, tick.text.c_str(), 0.0f, 0.5f);
  }
  if (!heatmap.colorbar_label.empty())
    text(list, c->font, c->title_x, c->title_bottom, ink, heatmap.colorbar_label.c_str(), 0.5f, 1.0f);
}

// The plot rectangle of a chart, inside its frame, and the data -> pixel map.
struct Overlay::PlotArea {
  float left = 0, right = 0, top = 0, bottom = 0;
  float xr0 = 0, xr1 = 1, yr0 = 0, yr1 = 1;  // the data ranges
  float px(float x) const { return left + (x - xr0) / (xr1 - xr0) * (right - left); }
  float py(float y) const { return bottom - (y - yr0) / (yr1 - yr0) * (bottom - top); }
};

namespace {

// A boxplot's boxes. Boxes are axis-aligned: their coordinates are clamped to just outside the
// plot area, which the clip rectangle hides, so that values far outside the ranges stay finite.
template <class Area>
void draw_boxes(ImDrawList& list, const Chart& chart, const Area& a) {
  const auto cx = [&](float x) { return std::clamp(a.px(x), a.left - 10.0f, a.right + 10.0f); };
  const auto cy = [&](float y) { return std::clamp(a.py(y), a.top - 10.0f, a.bottom + 10.0f); };
  const std::size_t boxes = std::min(chart.boxes.size(), static_cast<std::size_t>(kMaxChartBoxes));
  for (std::size_t b = 0; b < boxes; ++b) {
    const ChartBox& box = chart.boxes[b];
    const float x0 = cx(box.x - box.half_width), x1 = cx(box.x + box.half_width), xm = cx(box.x);
    const ImU32 stroke = to_u32(box.stroke);
    list.AddLine(ImVec2(xm, cy(box.whisker_low)), ImVec2(xm, cy(box.q1)), stroke, 1.2f);
    list.AddLine(ImVec2(xm, cy(box.q3)), ImVec2(xm, cy(box.whisker_high)), stroke, 1.2f);
    const float cap = 0.25f * (x1 - x0);
    list.AddLine(ImVec2(xm - cap, cy(box.whisker_low)), ImVec2(xm + cap, cy(box.whisker_low)), stroke, 1.2f);
    list.AddLine(ImVec2(xm - cap, cy(box.whisker_high)), ImVec2(xm + cap, cy(box.whisker_high)), stroke, 1.2f);
    list.AddRectFilled(ImVec2(x0, cy(box.q3)), ImVec2(x1, cy(box.q1)), to_u32(box.fill));
    list.AddRect(ImVec2(x0, cy(box.q3)), ImVec2(x1, cy(box.q1)), stroke, 0.0f, 0, 1.2f);
    list.AddLine(ImVec2(x0, cy(box.median)), ImVec2(x1, cy(box.median)), stroke, 2.5f);
    const std::size_t outliers = std::min(box.outliers.size(), static_cast<std::size_t>(kMaxChartOutliers));
    for (std::size_t k = 0; k < outliers; ++k) {
      const float y = a.py(box.outliers[k]);
      if (!(y >= a.top - 4.0f && y <= a.bottom + 4.0f) || !(xm >= a.left - 4.0f && xm <= a.right + 4.0f)) continue;
      list.AddCircle(ImVec2(xm, y), 3.0f, stroke, 12, 1.0f);
    }
  }
}

// A run of visible pixel points drawn: reduced to its extremes per pixel column
// (column_extremes), in pieces (kPolylinePiece).
void draw_run(ImDrawList& list, std::vector<ImVec2>& run, ImU32 colour, float width) {
  const std::vector<ImVec2> drawn = column_extremes(run);
  if (drawn.size() < run.size()) {
    // Reduced, it turns back and forth within columns: separate segments, as a polyline's
    // joins at such hairpins degenerate in Dear ImGui.
    for (std::size_t i = 0; i + 1 < drawn.size(); ++i) list.AddLine(drawn[i], drawn[i + 1], colour, width);
  } else {
    for (std::size_t first = 0; first + 1 < drawn.size(); first += kPolylinePiece - 1) {
      const std::size_t n = std::min(kPolylinePiece, drawn.size() - first);
      list.AddPolyline(drawn.data() + first, static_cast<int>(n), colour, 0, width);
    }
  }
  run.clear();
}

// The chart's lines: each segment clipped to the plot area in double, runs of visible points
// kept, points closer than kMinStep pixels to the last one kept dropped (draw_run draws a run).
template <class Area>
void draw_lines(ImDrawList& list, const Chart& chart, const Area& a) {
  constexpr double kMinStep = 0.02;
  const double margin = 4.0;
  const Eigen::Vector2d lo(a.left - margin, a.top - margin), hi(a.right + margin, a.bottom + margin);
  const double sx = (a.right - a.left) / (static_cast<double>(a.xr1) - a.xr0);
  const double sy = (a.bottom - a.top) / (static_cast<double>(a.yr1) - a.yr0);
  const auto pixel = [&](const Eigen::Vector2f& p) {
    return Eigen::Vector2d(a.left + (p.x() - static_cast<double>(a.xr0)) * sx,
                           a.bottom - (p.y() - static_cast<double>(a.yr0)) * sy);
  };
  const auto near = [&](const ImVec2& p, const ImVec2& q) {
    return std::abs(p.x - q.x) < kMinStep && std::abs(p.y - q.y) < kMinStep;
  };
  long long budget = kMaxChartPoints;
  for (const ChartLine& line : chart.lines) {
    const ImU32 colour = to_u32(line.color);
    const float width = std::clamp(line.width, 0.0f, static_cast<float>(kMaxPixelSize));
    if (!(width > 0.0f)) continue;
    std::vector<ImVec2> run;
    const std::size_t n = static_cast<std::size_t>(
        std::min<long long>(static_cast<long long>(line.points.size()), budget));
    budget -= static_cast<long long>(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Eigen::Vector2d pa = pixel(line.points[i]), pb = pixel(line.points[i + 1]);
      if (!pa.allFinite() || !pb.allFinite() || !clip_segment(pa, pb, lo, hi)) {
        draw_run(list, run, colour, width);
        continue;
      }
      const ImVec2 fa(static_cast<float>(pa.x()), static_cast<float>(pa.y()));
      const ImVec2 fb(static_cast<float>(pb.x()), static_cast<float>(pb.y()));
      if (run.empty() || !near(run.back(), fa)) {
        draw_run(list, run, colour, width);
        run.push_back(fa);
      }
      // The end of a segment is kept if it moved, or if it is the end of the line or of its run.
      if (!near(run.back(), fb) || i + 2 == n) run.push_back(fb);
    }
    draw_run(list, run, colour, width);
  }
}

}  // namespace

void Overlay::draw_chart(ImDrawList& list, const Chart& chart) const {
  const float fs = std::min(chart.font_size, static_cast<float>(kMaxFontSize));
  if (!(fs > 0.0f) || !chart.origin.allFinite() || !chart.size.allFinite() ||
      !(chart.origin.cwiseAbs().maxCoeff() <= kMaxPixelCoordinate) ||
      !(chart.size.cwiseAbs().maxCoeff() <= kMaxPixelCoordinate)) {
    return;
  }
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
  PlotArea area;
  if (!chart_axes(list, chart, fs, area)) return;
  list.PushClipRect(ImVec2(area.left, area.top), ImVec2(area.right, area.bottom), true);
  draw_boxes(list, chart, area);
  draw_lines(list, chart, area);
  list.PopClipRect();
}

// The axes, ticks, grid and axis labels; false if there is no plot area or no drawable range
// (then only what could be drawn is).
bool Overlay::chart_axes(ImDrawList& list, const Chart& chart, float fs, PlotArea& a) const {
  const bool ranged = drawable_range(chart.x_range.x(), chart.x_range.y()) &&
                      drawable_range(chart.y_range.x(), chart.y_range.y());
  a.xr0 = chart.x_range.x(), a.xr1 = chart.x_range.y();
  a.yr0 = chart.y_range.x(), a.yr1 = chart.y_range.y();
  const float xr0 = a.xr0, xr1 = a.xr1, yr0 = a.yr0, yr1 = a.yr1;
  // The tick labels, so that the plot area leaves room for them inside the chart's rectangle.
  const int y_ticks = ranged ? std::min(chart.y_ticks, kMaxChartTicks) : 0;
  const int x_ticks = ranged ? std::min(chart.x_ticks, kMaxChartTicks) : 0;
  const std::size_t categories =
      ranged ? std::min(chart.x_tick_labels.size(), static_cast<std::size_t>(kMaxChartCategories)) : 0;
  std::vector<std::string> y_labels, x_labels;
  float widest_y = 0.0f;
  for (int i = 0; i < y_ticks && y_ticks > 1; ++i) {
    y_labels.push_back(format_value(yr0 + (yr1 - yr0) * i / (y_ticks - 1)));
    widest_y = std::max(widest_y, text_width(fs, y_labels.back().c_str()));
  }
  if (categories == 0) {
    for (int i = 0; i < x_ticks && x_ticks > 1; ++i) {
      x_labels.push_back(format_value(xr0 + (xr1 - xr0) * i / (x_ticks - 1)));
    }
  }
  const float last_x_half = x_labels.empty() ? 0.0f : 0.5f * text_width(fs, x_labels.back().c_str());
  const float c0x = chart.origin.x(), c0y = chart.origin.y();
  const float c1x = c0x + chart.size.x(), c1y = c0y + chart.size.y();
  a.left = c0x + std::max(fs * 4.0f, widest_y + 12.0f);
  a.right = c1x - std::max(fs * 1.0f, last_x_half + 2.0f);
  a.top = c0y + fs * (chart.title.empty() ? 1.0f : 2.4f), a.bottom = c1y - fs * 3.2f;
  const float left = a.left, right = a.right, top = a.top, bottom = a.bottom;
  if (right <= left || bottom <= top) return false;
  const ImU32 ink = to_u32(chart.axis_color);
  const ImU32 grid = to_u32(rgba(0.85f, 0.85f, 0.85f));
  for (std::size_t i = 0; i < y_labels.size(); ++i) {
    const float y = a.py(yr0 + (yr1 - yr0) * static_cast<float>(i) / (y_ticks - 1));
    list.AddLine(ImVec2(left, y), ImVec2(right, y), grid, 1.0f);
    list.AddLine(ImVec2(left - 5.0f, y), ImVec2(left, y), ink, 1.0f);
    text(list, fs, left - 8.0f, y, chart.axis_color, y_labels[i].c_str(), 1.0f, 0.5f);
  }
  for (std::size_t i = 0; i < categories; ++i) {
    const float x = a.px(static_cast<float>(i + 1));
    if (!(x >= left - 1.0f && x <= right + 1.0f)) continue;  // outside the x range
    list.AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 5.0f), ink, 1.0f);
    text(list, fs, x, bottom + 8.0f, chart.axis_color, chart.x_tick_labels[i].c_str(), 0.5f, 0.0f);
  }
  for (std::size_t i = 0; i < x_labels.size(); ++i) {
    const float x = a.px(xr0 + (xr1 - xr0) * static_cast<float>(i) / (x_ticks - 1));
    list.AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 5.0f), ink, 1.0f);
    text(list, fs, x, bottom + 8.0f, chart.axis_color, x_labels[i].c_str(), 0.5f, 0.0f);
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
  return ranged;
}

void Overlay::draw_matrix(ImDrawList& list, const Chart& chart, const ChartMatrix& m) const {
  if (m.rows <= 0 || m.cols <= 0 || m.rows > kMaxMatrixSide || m.cols > kMaxMatrixSide ||
      m.values.size() != static_cast<std::size_t>(m.rows) * m.cols || !drawable_range(m.low, m.high)) {
    return;
  }
  const float fs = std::min(chart.font_size, static_cast<float>(kMaxFontSize));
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
