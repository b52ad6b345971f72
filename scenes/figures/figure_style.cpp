#include "scenes/figures/figure_style.hpp"

#include <algorithm>
#include <cmath>

#include "scenes/figures/canvas.hpp"
#include "render/colormap.hpp"
#include "render/ticks.hpp"

namespace riemlab::figures::style {
namespace {

// A label whose main line's bottom-left corner is at (x, y), never hidden.
render::Label fixed_text(const std::string& text, float x, float y, float size, const render::Color& colour) {
  render::Label l;
  l.text = text;
  l.pixel = Eigen::Vector2f(x, y);
  l.offset = Eigen::Vector2f::Zero();
  l.size = size;
  l.color = colour;
  l.hide_behind_sphere = false;
  return l;
}

}  // namespace

render::Color diverging(double v) {
  const double t = (std::clamp(std::isfinite(v) ? v : 0.0, -1.0, 1.0) + 1.0) / 2.0;
  const Eigen::Vector3f c = render::colormap(render::Colormap::diverging, static_cast<float>(t));
  return render::rgba(c[0], c[1], c[2]);
}

std::string title_text(const std::string& name, const std::string& text) {
  // "fig3a"; "s2_tracking" is beyond the paper
  if (name.rfind("fig", 0) != 0) return "Beyond the paper: " + text;
  return "Fig. " + name.substr(3) + ": " + text;
}

void add_title(render::Scene& panel, const std::string& title) {
  panel.labels.push_back(fixed_text(title, kMargin, kTitleBottom, kTitleSize, kInk));
}

void add_heading(render::Scene& panel, const std::string& text, float centre_x, int line) {
  const float y = kTitleBottom + kHeadingPitch * static_cast<float>(line + 1);
  const float x = centre_x >= 0.0f ? centre_x - 0.5f * static_cast<float>(text_width(text, kHeadingSize)) : kMargin;
  panel.labels.push_back(fixed_text(text, x, y, kHeadingSize, kSecondaryInk));
}

void add_heading_at(render::Scene& panel, const std::string& text, float left_x, int line) {
  const float y = kTitleBottom + kHeadingPitch * static_cast<float>(line + 1);
  panel.labels.push_back(fixed_text(text, left_x, y, kHeadingSize, kSecondaryInk));
}

std::vector<std::string> wrap(const std::string& text, double width, double size) {
  std::vector<std::string> lines;
  std::string line, word;
  const auto flush_word = [&]() {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(candidate, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ') flush_word();
    else word += c;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

float add_notes(render::Scene& panel, const std::vector<std::string>& notes, double width) {
  if (notes.empty()) return kNotesBottom;
  std::vector<std::vector<std::string>> wrapped;
  for (const std::string& note : notes) wrapped.push_back(wrap(note, width - 2.0 * kMargin, kNoteSize));
  // From the bottom up.
  float bottom = kNotesBottom;
  for (auto note = wrapped.rbegin(); note != wrapped.rend(); ++note) {
    for (auto line = note->rbegin(); line != note->rend(); ++line) {
      panel.labels.push_back(fixed_text(*line, kMargin, bottom, kNoteSize, kSecondaryInk));
      bottom -= kNotePitch;
    }
    bottom -= kNoteGap;
  }
  return bottom + kNoteGap + kNotePitch - kNoteSize;
}

std::string eq(int n) { return "eq. (" + std::to_string(n) + ")"; }

std::string eqs(int first, int last) {
  return "eqs. (" + std::to_string(first) + ")" + kEnDash + "(" + std::to_string(last) + ")";
}

std::string eqs(std::initializer_list<int> numbers) {
  std::string out = "eqs. ";
  std::size_t i = 0;
  for (int n : numbers) {
    if (i > 0) out += i + 1 == numbers.size() ? " and " : ", ";
    out += '(';
    out += std::to_string(n);
    out += ')';
    ++i;
  }
  return out;
}

std::string range(const std::string& a, const std::string& b) { return a + kEnDash + b; }
std::string range(int a, int b) { return range(std::to_string(a), std::to_string(b)); }

std::string number(double value, int decimals) { return render::tick_label(value, decimals); }

}  // namespace riemlab::figures::style
