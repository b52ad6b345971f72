// The figures' style, written once and used by every figure (docs/figures.md, "Style"): the
// title, the panels' headings, the notes, how equations and ranges are written, numbers, and the
// sizes and colours of text. Sizes are design pixels (a picture 1024 high; figure_renderer.hpp
// scales them). Colour-bar ticks at round values are render/ticks.hpp, label leaders
// render/label_layout.hpp; how a 3-D drawing is fitted between the headings and the notes is
// framing.hpp.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::figures::style {

// ---- text sizes (design pixels: the line height) ----
inline constexpr float kTitleSize = 30.0f;    // "Fig. 3a: ..."
inline constexpr float kHeadingSize = 24.0f;  // a panel's own heading, gray
inline constexpr float kNoteSize = 24.0f;     // the notes at the bottom, gray
inline constexpr float kLabelSize = 26.0f;    // a point's label (μ₁, g, N(x))
inline constexpr float kSmallestText = 18.0f; // nothing smaller anywhere: tick values, cell values

// ---- where they go ----
inline constexpr float kMargin = 24.0f;          // left margin of the title, headings and notes
inline constexpr float kTitleBottom = 48.0f;     // the title's line ends here
inline constexpr float kHeadingPitch = 36.0f;    // heading line k ends at kTitleBottom + (k + 1) pitch
inline constexpr float kNotePitch = 31.0f;       // between note lines
inline constexpr float kNotesBottom = 1008.0f;   // the last note line ends here (of 1024)
inline constexpr float kNoteGap = 8.0f;          // extra space between two notes

// ---- colours ----
inline const render::Color kInk = render::rgba(0.05f, 0.05f, 0.05f);
inline const render::Color kSecondaryInk = render::rgba(0.3f, 0.3f, 0.32f);  // headings, notes
// The dark halo of a label drawn in yellow over a sphere (the reproduction's label).
inline const render::Color kYellowOutline = render::rgba(0.35f, 0.27f, 0.0f);

// A diverging colour map for a signed quantity v in [-1, 1] (a correlation, Fig. 8b): blue below
// 0, white at 0, red above, darker the larger |v| (clamped outside [-1, 1]): render::Colormap::
// diverging at (v + 1) / 2.
render::Color diverging(double v);

// The title "Fig. 3a: text" of the figure named "fig3a" ("Beyond the paper: text" for others).
std::string title_text(const std::string& figure, const std::string& text);
void add_title(render::Scene& panel, const std::string& title);

// A heading of a panel, in gray, on line `line` under the title: left-aligned at the margin, or
// centred at `centre_x` design pixels.
void add_heading(render::Scene& panel, const std::string& text, float centre_x = -1.0f, int line = 0);
// The same, left-aligned at `left_x` design pixels (the columns of one panel: Fig. 6).
void add_heading_at(render::Scene& panel, const std::string& text, float left_x, int line = 0);

// Notes at the bottom of a panel `width` design pixels wide (the legend of its marks), in gray:
// each wrapped to the width, the last one's last line ending at kNotesBottom. Returns the top of
// the block (design pixels), what framing.hpp fits the drawing above.
float add_notes(render::Scene& panel, const std::vector<std::string>& notes, double width = 1024.0);

// `text` split at spaces into lines at most `width` design pixels wide when set at `size` (a word
// longer than the width gets a line of its own).
std::vector<std::string> wrap(const std::string& text, double width, double size);

// ---- how text writes mathematics and numbers ----
inline constexpr const char* kEnDash = "\u2013";  // ranges: 2–5, eqs. (13)–(15)

// "eq. (12)".
std::string eq(int number);
// "eqs. (13)–(15)"; "eqs. (26)–(27)" for two consecutive ones.
std::string eqs(int first, int last);
// "eqs. (12) and (16)", "eqs. (1), (4) and (9)".
std::string eqs(std::initializer_list<int> numbers);
// "a–b".
std::string range(const std::string& a, const std::string& b);
std::string range(int a, int b);
// `value` with `decimals` decimals and a true minus sign (render::tick_label).
std::string number(double value, int decimals);

}  // namespace riemlab::figures::style
