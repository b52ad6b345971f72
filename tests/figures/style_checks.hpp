// Checks of the figures' style (scenes/figures/figure_style.hpp, docs/figures.md "Style") that the
// tests apply to every figure: how text writes equations, ranges and numbers, ink at a panel's
// edges, empty bands across a picture. Plain functions of a text or a picture, so that they can be
// run on any picture (tests/figures/test_figure_style.cpp runs them on made-up ones too, to show
// that each can fail).
#pragma once

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "tests/figures/image_checks.hpp"

namespace riemlab::figures::test {

// What is wrong with how `text` (a label, a note, a table's cell) writes equations, ranges,
// numbers and line styles: empty if nothing.
inline std::vector<std::string> text_style_problems(const std::string& text) {
  std::vector<std::string> problems;
  const auto found = [&](const std::regex& r) { return std::regex_search(text, r); };
  // "eq. (12)", "eqs. (13)–(15)": never "eq. 12", "eqs. 13-15", "eq 12", "equation 12".
  if (found(std::regex(R"(\beqs?\.?\s*[0-9])")) || found(std::regex(R"(\beqs?\s+\()")))
    problems.push_back("an equation reference not written \"eq. (N)\" or \"eqs. (N)–(M)\"");
  // Ranges with an en dash: "2–5", "(13)–(15)", never a hyphen between numbers.
  if (found(std::regex(R"([0-9)]-[0-9(])"))) problems.push_back("a range written with a hyphen");
  // The renderer draws solid and dashed lines only.
  if (text.find("dotted") != std::string::npos) problems.push_back("\"dotted\": no line is dotted");
  // Powers of ten in Unicode: 10⁻⁶, not 1e-6.
  if (found(std::regex(R"([0-9]e-[0-9])"))) problems.push_back("an ASCII exponent (1e-6)");
  // Names from the code.
  for (const char* code : {".hpp", ".cpp", "engine/", "parameters.", "NOTES"})
    if (text.find(code) != std::string::npos) problems.push_back(std::string("a name from the code: ") + code);
  return problems;
}

// Pixels that are not background in the outermost `margin` columns and rows of the rectangle
// [x0, x0 + width) x [0, height) of the picture (a panel).
inline int ink_at_edges(const render::Image& image, int x0, int width, int margin = 2) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x0 + width; ++x) {
      const bool edge = x < x0 + margin || x >= x0 + width - margin || y < margin || y >= image.height - margin;
      if (edge && !is_white(image, x, y)) ++count;
    }
  return count;
}

// The empty horizontal bands of a picture: rows with no ink (within `tolerance` of white), as the
// tallest run between inked rows, and the empty margins above the first and below the last inked
// row. All in rows of the picture.
struct EmptyBands {
  int widest_inside = 0;
  int top = 0, bottom = 0;
};
inline EmptyBands empty_bands(const render::Image& image, int tolerance = 8) {
  std::vector<bool> inked(static_cast<std::size_t>(image.height), false);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width && !inked[static_cast<std::size_t>(y)]; ++x)
      inked[static_cast<std::size_t>(y)] = !is_white(image, x, y, tolerance);
  EmptyBands b;
  const auto first = std::find(inked.begin(), inked.end(), true);
  if (first == inked.end()) {
    b.top = b.bottom = image.height;
    return b;
  }
  const auto last = std::find(inked.rbegin(), inked.rend(), true);
  b.top = static_cast<int>(first - inked.begin());
  b.bottom = static_cast<int>(last - inked.rbegin());
  int run = 0;
  for (auto it = first; it != last.base(); ++it) {
    run = *it ? 0 : run + 1;
    b.widest_inside = std::max(b.widest_inside, run);
  }
  return b;
}

}  // namespace riemlab::figures::test
