// The layout of a show figure (show_layout.hpp).
#include "app/show/show_layout.hpp"

#include "engine/errors.hpp"

namespace riemlab::show {
namespace {

// The number's digits as Unicode superscripts (ℝ¹², not ℝ^12).
std::string superscript(int n) {
  static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  const std::string digits = std::to_string(n);
  std::string out;
  for (char c : digits) out += kDigits[c - '0'];
  return out;
}

bool is_r3(const Manifold& m, int f) { return f >= 0 && f < m.factor_count() && m.factor(f).name() == "R3"; }

int position_factor_of(const Manifold& m, int f, int axis) {
  if (f - 1 != axis && is_r3(m, f - 1)) return f - 1;
  if (f + 1 != axis && is_r3(m, f + 1)) return f + 1;
  return -1;
}

}  // namespace

std::string factor_symbol(const Manifold& m, int factor) {
  const std::string name = m.factor(factor).name();
  if (name == "S2") return "S²";
  if (name == "S3") return "S³";
  return "ℝ" + superscript(m.factor(factor).dim());
}

const char* kind_name(PanelKind kind) {
  switch (kind) {
    case PanelKind::chart: return "chart";
    case PanelKind::sphere: return "sphere";
    case PanelKind::orientation: return "orientation";
  }
  return "";
}

Layout plan_layout(const Manifold& m, int axis) {
  Layout layout;
  layout.axis = axis;
  for (int f = 0; f < m.factor_count(); ++f) {
    if (f == axis) continue;
    PanelPlan p;
    p.factor = f;
    const std::string name = m.factor(f).name();
    p.kind = name == "S2" ? PanelKind::sphere : name == "S3" ? PanelKind::orientation : PanelKind::chart;
    if (p.kind == PanelKind::orientation) p.position_factor = position_factor_of(m, f, axis);
    layout.panels.push_back(p);
  }
  const int n = static_cast<int>(layout.panels.size());
  if (n > kMaxPanels)
    throw DataError("the model's manifold " + m.key() + " has " + std::to_string(n) + " factors to draw" +
                    (axis >= 0 ? " besides the input (factor " + std::to_string(axis) + ")" : std::string()) +
                    "; riemlab show lays out at most " + std::to_string(kMaxPanels));
  layout.columns = n <= 3 ? n : n == 4 ? 2 : n <= 6 ? 3 : 4;
  layout.rows = n <= 3 ? 1 : 2;
  return layout;
}

}  // namespace riemlab::show
