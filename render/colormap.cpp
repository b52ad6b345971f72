#include "render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace riemlab::render {
namespace {

// Jet: each channel a clamped tent of slope 4, centred at 3/4 (red), 1/2 (green), 1/4 (blue).
Eigen::Vector3f paper(float t) {
  const auto tent = [t](float centre) {
    return std::clamp(1.5f - std::abs(4.0f * t - 4.0f * centre), 0.0f, 1.0f);
  };
  return {tent(0.75f), tent(0.5f), tent(0.25f)};
}

// Viridis sampled at t = 0, 1/8, ..., 1, linearly interpolated between the samples (within ~2%
// of the full map in each channel).
constexpr std::array<std::array<float, 3>, 9> kViridis = {{{0.267f, 0.005f, 0.329f},
                                                            {0.283f, 0.141f, 0.458f},
                                                            {0.230f, 0.322f, 0.546f},
                                                            {0.164f, 0.471f, 0.558f},
                                                            {0.128f, 0.567f, 0.551f},
                                                            {0.135f, 0.659f, 0.518f},
                                                            {0.369f, 0.789f, 0.383f},
                                                            {0.678f, 0.864f, 0.190f},
                                                            {0.993f, 0.906f, 0.144f}}};

// The colour at t in [0, 1] of stops at t = 0, 1 / (N - 1), ..., 1, linear between them.
template <std::size_t N>
Eigen::Vector3f piecewise(const std::array<std::array<float, 3>, N>& stops, float t) {
  const float x = t * static_cast<float>(N - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), N - 2);
  const float f = x - static_cast<float>(i);
  const auto& a = stops[i];
  const auto& b = stops[i + 1];
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

// Blue-white-red: five stops at t = 0, 1/4, 1/2, 3/4, 1, linear between them.
constexpr std::array<std::array<float, 3>, 5> kDiverging = {{{0.13f, 0.27f, 0.62f},
                                                             {0.53f, 0.68f, 0.89f},
                                                             {0.97f, 0.97f, 0.97f},
                                                             {0.94f, 0.60f, 0.50f},
                                                             {0.66f, 0.09f, 0.13f}}};

}  // namespace

Eigen::Vector3f colormap(Colormap map, float t) {
  if (std::isnan(t)) t = 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  switch (map) {
    case Colormap::viridis: return piecewise(kViridis, t);
    case Colormap::diverging: return piecewise(kDiverging, t);
    case Colormap::paper: break;
  }
  return paper(t);
}

std::string_view colormap_name(Colormap map) {
  switch (map) {
    case Colormap::viridis: return "viridis";
    case Colormap::diverging: return "diverging";
    case Colormap::paper: break;
  }
  return "paper";
}

}  // namespace riemlab::render
