// The legends of a show figure's panels (show_notes.hpp).
#include "app/show/show_notes.hpp"

#include <cmath>
#include <cstdio>

#include "scenes/figures/figure_style.hpp"

namespace riemlab::show {

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", std::abs(v) < 5e-324 ? 0.0 : v);
  std::string s = b;
  if (s.rfind('-', 0) == 0) s = "\u2212" + s.substr(1);
  return s;
}

std::string literal_text(std::string_view name) {
  std::string out;
  for (const char c : name) {
    if (c == '_' || c == '^' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string data_note(const Drawn& d) {
  if (d.demonstrations == 0) return "";
  if (d.data_hidden)
    return "the demonstrations are not drawn: in the frames' coordinates they need their frames "
           "(the frames file given to riemlab fit)";
  const std::size_t drawn = std::min(d.demonstrations, kMaxDrawnDemonstrations);
  std::string n = drawn == d.demonstrations ? "the " + std::to_string(d.demonstrations)
                                            : std::to_string(drawn) + " of the " + std::to_string(d.demonstrations);
  if (d.local_view) return "light: " + n + " demonstrations seen from each frame, in its colour";
  return "gray: " + n + " demonstrations";
}

std::string models_note(const Drawn& d) {
  if (d.models.size() == 1 && d.models.front().name.empty()) return "purple: " + d.models_phrase();
  std::string names;
  for (std::size_t j = 0; j < d.models.size(); ++j)
    names += (j ? (j + 1 == d.models.size() ? " and " : ", ") : "") + colours::frame_name(j) + " frame " +
             std::to_string(j + 1);
  return names + ": " + d.models_phrase() + (d.local_view ? ", each in its frame's own coordinates"
                                                          : ", moved to the new frames (" + figures::style::eqs(26, 27) + ")");
}

std::string reproduction_note(const Drawn& d) {
  if (!d.reproduction) return "";
  const bool product = !d.frames.empty();
  return "orange: the reproduction, " +
         std::string(product ? "the product (" + figures::style::eqs(12, 15) + ") of the frames' GMR"
                             : "GMR (" + figures::style::eqs(19, 25) + ")") +
         (d.reproduction_source.rfind("the file", 0) == 0 ? ", from " + d.reproduction_source
                                                           : " on " + d.axis_name);
}

std::string conditioned_note(const Drawn& d) {
  if (!d.conditioned) return "";
  return "black: the reproduction at " + d.axis_name + " = " + number_text(d.conditioned->axis_values.front());
}

}  // namespace riemlab::show
