// The overlay's font, measured without a GL context: which TrueType file the overlay loads, the
// code points it bakes, and the width of a text at a pixel size, computed as Dear ImGui computes
// it (the sum of the glyphs' advances, no kerning), so that a layout made here (label_layout.hpp,
// the SVG writer) matches what the overlay draws. And the label markup: a label's text may write
// subscripts and superscripts as in TeX, `μ_{A,b}`, `A∥_g^h`, `x_1` (one code point after _ or ^,
// or a group in braces; `\_`, `\^`, `\\` for the characters themselves).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace riemlab::render {

// TrueType files tried in order for the overlay's font (DejaVu Sans has every glyph the figures
// use: Greek, sub- and superscripts, arrows, mathematical operators).
inline constexpr const char* kFontFiles[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                             "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf"};

// The code points the overlay bakes, as Dear ImGui's zero-terminated [first, last] pairs: Basic
// Latin and Latin-1 (², ³, ·, ×), spacing modifier letters (ʰ) and combining accents (μ̃, q̂),
// Greek, phonetic superscripts (ᵍ, ᵇ, ᴬ, ᵀ), general punctuation (‖), super- and subscripts
// (⁻¹, ₁, ₚ), letterlike symbols (ℝ), arrows (→), mathematical operators (∥, ∈, ≤, ∑).
inline constexpr unsigned short kGlyphRanges[] = {
    0x0020, 0x00FF, 0x02B0, 0x036F, 0x0370, 0x03FF, 0x1D00, 0x1DBF, 0x2000, 0x206F,
    0x2070, 0x209F, 0x2100, 0x214F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0};

// The first of kFontFiles that exists, or "" (the overlay then uses ImGui's built-in font).
const std::string& overlay_font_file();

// Decodes UTF-8 as Dear ImGui does: a malformed sequence is U+FFFD and consumes one byte.
std::vector<char32_t> decode_utf8(std::string_view text);

class TextMetrics {
 public:
  // The overlay's font (overlay_font_file(); ImGui's built-in font, 7/13 em per glyph, without
  // one). Loaded once.
  static const TextMetrics& overlay();

  // Width in pixels of `text` (UTF-8, no markup) set at `size` pixels (the line height).
  float width(std::string_view text, float size) const;
  // Whether the overlay draws `c` with its own glyph: the code point is baked (kGlyphRanges) and
  // the font has it (otherwise ImGui draws '?').
  bool has_glyph(char32_t c) const;
  // The baseline's distance below the top of a line `size` pixels high.
  float baseline(float size) const { return ascent_ * size; }
  // The font's em for a line `size` pixels high (ImGui sizes a font by its line height, ascent -
  // descent; CSS and SVG by its em): the font-size an SVG text needs to match.
  float em(float size) const { return em_ * size; }

  TextMetrics(const TextMetrics&) = delete;
  TextMetrics& operator=(const TextMetrics&) = delete;
  ~TextMetrics();

 private:
  TextMetrics();
  float advance(char32_t c) const;  // at size 1

  std::vector<unsigned char> file_;  // the TrueType file, empty for the built-in font
  struct Font;
  Font* font_ = nullptr;
  float ascent_ = 0.8f;
  float em_ = 1.0f;
  float fallback_advance_ = 7.0f / 13.0f;
};

// ---- sub- and superscripts ----

// A piece of a label set on one baseline: the main line, a subscript or a superscript.
struct TextRun {
  enum class Kind { normal, subscript, superscript };
  std::string text;
  Kind kind = Kind::normal;
  bool stacked = false;  // a script directly after the other kind of script shares its x (x_g^h)
};

// The runs of a label's text (markup in the header comment). Never throws: an unclosed brace
// takes the rest of the text.
std::vector<TextRun> parse_markup(std::string_view text);

// A run placed: its text, its size, its top-left corner relative to the top-left corner of the
// main line (which is `size` pixels high).
struct PlacedRun {
  std::string text;
  float size = 0.0f;
  float x = 0.0f, y = 0.0f;
};

// A label's text laid out at `size` pixels: the runs and the extent of the whole, relative to the
// top-left corner of the main line: x in [0, width], y in [top, bottom] (top < 0 when a
// superscript rises above the line, bottom > size when a subscript hangs below it).
struct TextLayout {
  std::vector<PlacedRun> runs;
  float width = 0.0f;
  float top = 0.0f;
  float bottom = 0.0f;
};

inline constexpr float kScriptScale = 0.7f;       // a script's size, of the main size
inline constexpr float kSubscriptDrop = 0.42f;    // its top below the line's top, of the size
inline constexpr float kSuperscriptRise = 0.14f;  // its top above the line's top, of the size

TextLayout layout_text(std::string_view text, float size,
                       const TextMetrics& metrics = TextMetrics::overlay());

}  // namespace riemlab::render
