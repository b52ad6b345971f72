// The legends of a show figure's panels (show_notes.cpp): every mark a panel draws named once,
// in the figures' style (docs/figures.md, "Style": notes, equations, ranges).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/show/show_drawn.hpp"

namespace riemlab::show {

std::string data_note(const Drawn& d);          // "gray: the 8 demonstrations"
std::string models_note(const Drawn& d);        // "purple: the K = 5 components", frames' colours
std::string reproduction_note(const Drawn& d);  // "orange: GMR (eqs. (19)–(25)) on t ..."
std::string conditioned_note(const Drawn& d);   // "black: GMR at t = 0.42"
std::string number_text(double v);              // 3 significant digits, a true minus sign
// A name from a file (a file name, a column) as a label's text: its '_', '^' and '\\' escaped, so
// that "reach_gmm.json" is not set with a subscript (render/text_metrics.hpp).
std::string literal_text(std::string_view name);

}  // namespace riemlab::show
