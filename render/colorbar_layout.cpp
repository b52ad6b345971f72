#include "render/colorbar_layout.hpp"

#include <algorithm>

#include "render/ticks.hpp"

namespace riemlab::render {

std::optional<ColorbarLayout> colorbar_layout(const Scene& scene, const Viewport& viewport,
                                              const TextMetrics& metrics) {
  if (!(scene.sphere.visible && scene.sphere.heatmap && scene.sphere.heatmap->colorbar)) return std::nullopt;
  const Heatmap& heatmap = *scene.sphere.heatmap;
  const float h = static_cast<float>(viewport.height), w = static_cast<float>(viewport.width);
  ColorbarLayout c;
  c.font = std::clamp(h / 48.0f, 12.0f, 28.0f);
  const float bar_w = std::max(12.0f, c.font * 1.1f);
  c.top = 0.18f * h;
  c.bottom = 0.82f * h;
  float widest = 0.0f;
  std::vector<double> values;
  int decimals = 0;
  if (drawable_range(heatmap.low, heatmap.high)) {
    const Ticks t = round_ticks(heatmap.low, heatmap.high);
    values = t.values;
    decimals = t.decimals;
  }
  for (double v : values) widest = std::max(widest, metrics.width(tick_label(v, decimals), c.font));
  // Room on the right for the widest value, so that none is cut at the image's edge.
  const float right_margin = std::max(c.font * 3.0f, widest + c.font * 0.9f);
  c.x1 = w - right_margin;
  c.x0 = c.x1 - bar_w;
  for (int i = 0; i < kColorbarStrips; ++i) {
    const float n = kColorbarStrips;
    c.strips.push_back({c.top + (c.bottom - c.top) * i / n, c.top + (c.bottom - c.top) * (i + 1) / n + 0.5f,
                        1.0f - static_cast<float>(i) / n, 1.0f - static_cast<float>(i + 1) / n});
  }
  c.ink = rgba(0.1f, 0.1f, 0.1f);
  c.tick_end = c.x1 + c.font * 0.35f;
  c.text_x = c.x1 + c.font * 0.5f;
  c.box = Eigen::AlignedBox2f(Eigen::Vector2f(c.x0, c.top), Eigen::Vector2f(c.x1, c.bottom));
  for (double v : values) {
    const float t = static_cast<float>((v - heatmap.low) / (static_cast<double>(heatmap.high) - heatmap.low));
    ColorbarTick tick{v, c.bottom - t * (c.bottom - c.top), tick_label(v, decimals)};
    c.box.extend(Eigen::Vector2f(c.text_x + metrics.width(tick.text, c.font), tick.y + 0.5f * c.font));
    c.box.extend(Eigen::Vector2f(c.x1, tick.y - 0.5f * c.font));
    c.ticks.push_back(std::move(tick));
  }
  // The title centred over the bar, but kept inside the image.
  const float half = 0.5f * metrics.width(heatmap.colorbar_label, c.font);
  c.title_x = std::min(0.5f * (c.x0 + c.x1), w - half - 2.0f);
  c.title_bottom = c.top - c.font * 0.6f;
  if (!heatmap.colorbar_label.empty()) {
    c.box.extend(Eigen::Vector2f(c.title_x - half, c.title_bottom - c.font));
    c.box.extend(Eigen::Vector2f(c.title_x + half, c.title_bottom));
  }
  return c;
}

}  // namespace riemlab::render
