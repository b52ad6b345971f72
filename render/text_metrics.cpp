#include "render/text_metrics.hpp"

#include <stb_truetype.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

namespace riemlab::render {

const std::string& overlay_font_file() {
  static const std::string file = [] {
    for (const char* f : kFontFiles)
      if (std::filesystem::exists(f)) return std::string(f);
    return std::string();
  }();
  return file;
}

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    int length = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
    bool ok = length > 0 && i + length <= s.size();
    char32_t cp = length == 1 ? c : length == 2 ? (c & 0x1F) : length == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; ok && k < length; ++k) {
      ok = (byte(i + k) & 0xC0) == 0x80;
      cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(length);
  }
  return out;
}

struct TextMetrics::Font {
  stbtt_fontinfo info;
};

TextMetrics::TextMetrics() {
  const std::string& path = overlay_font_file();
  if (path.empty()) return;
  std::ifstream in(path, std::ios::binary);
  file_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  auto font = std::make_unique<Font>();
  if (file_.empty() || !stbtt_InitFont(&font->info, file_.data(), stbtt_GetFontOffsetForIndex(file_.data(), 0))) {
    file_.clear();
    return;
  }
  font_ = font.release();
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&font_->info, &ascent, &descent, &gap);
  // Dear ImGui scales a font to its pixel size with stbtt_ScaleForPixelHeight: ascent - descent
  // is the line height, and the baseline lies `ascent` below the top.
  ascent_ = static_cast<float>(ascent) / static_cast<float>(ascent - descent);
  em_ = stbtt_ScaleForPixelHeight(&font_->info, 1.0f) / stbtt_ScaleForMappingEmToPixels(&font_->info, 1.0f);
  fallback_advance_ = advance(U'?');
}

TextMetrics::~TextMetrics() { delete font_; }

const TextMetrics& TextMetrics::overlay() {
  static const TextMetrics metrics;
  return metrics;
}

namespace {
bool baked(char32_t c) {
  for (const unsigned short* r = kGlyphRanges; r[0] != 0; r += 2)
    if (c >= r[0] && c <= r[1]) return true;
  return false;
}
}  // namespace

bool TextMetrics::has_glyph(char32_t c) const {
  if (font_ == nullptr) return c >= 0x20 && c <= 0xFF;
  return baked(c) && stbtt_FindGlyphIndex(&font_->info, static_cast<int>(c)) != 0;
}

float TextMetrics::advance(char32_t c) const {
  if (font_ == nullptr) return 7.0f / 13.0f;  // ImGui's built-in ProggyClean: 7 px at 13 px
  const int glyph = baked(c) ? stbtt_FindGlyphIndex(&font_->info, static_cast<int>(c)) : 0;
  if (glyph == 0) return c == U'?' ? 0.5f : fallback_advance_;  // not baked: ImGui draws '?'
  int advance = 0, bearing = 0;
  stbtt_GetGlyphHMetrics(&font_->info, glyph, &advance, &bearing);
  return static_cast<float>(advance) * stbtt_ScaleForPixelHeight(&font_->info, 1.0f);
}

float TextMetrics::width(std::string_view text, float size) const {
  float w = 0.0f;
  for (char32_t c : decode_utf8(text)) w += advance(c);
  return w * size;
}

std::vector<TextRun> parse_markup(std::string_view s) {
  std::vector<TextRun> runs(1);
  // The length of the UTF-8 sequence starting at s[i].
  const auto sequence = [&](std::size_t i) {
    std::size_t n = 1;
    while (i + n < s.size() && (static_cast<unsigned char>(s[i + n]) & 0xC0) == 0x80) ++n;
    return n;
  };
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\\' && i + 1 < s.size() && (s[i + 1] == '_' || s[i + 1] == '^' || s[i + 1] == '\\')) {
      if (runs.back().kind != TextRun::Kind::normal) runs.push_back({});
      runs.back().text += s[i + 1];
      i += 2;
      continue;
    }
    if ((c == '_' || c == '^') && i + 1 < s.size()) {
      TextRun script;
      script.kind = c == '_' ? TextRun::Kind::subscript : TextRun::Kind::superscript;
      const TextRun& last = runs.back();
      script.stacked = last.kind != TextRun::Kind::normal && last.kind != script.kind && !last.stacked;
      if (s[i + 1] == '{') {
        const std::size_t close = s.find('}', i + 2);
        const std::size_t end = close == std::string_view::npos ? s.size() : close;
        script.text = std::string(s.substr(i + 2, end - (i + 2)));
        i = close == std::string_view::npos ? s.size() : close + 1;
      } else {
        const std::size_t n = sequence(i + 1);
        script.text = std::string(s.substr(i + 1, n));
        i += 1 + n;
      }
      if (runs.back().kind == TextRun::Kind::normal && runs.back().text.empty()) runs.pop_back();
      runs.push_back(std::move(script));
      continue;
    }
    if (runs.back().kind != TextRun::Kind::normal) runs.push_back({});
    const std::size_t n = sequence(i);
    runs.back().text += std::string(s.substr(i, n));
    i += n;
  }
  if (runs.size() > 1 && runs.back().kind == TextRun::Kind::normal && runs.back().text.empty()) runs.pop_back();
  return runs;
}

TextLayout layout_text(std::string_view text, float size, const TextMetrics& metrics) {
  TextLayout out;
  out.top = 0.0f;
  out.bottom = size;
  float x = 0.0f;
  float script_start = 0.0f, script_end = 0.0f;  // x range of the last script (for stacking)
  for (const TextRun& r : parse_markup(text)) {
    PlacedRun p;
    p.text = r.text;
    if (r.kind == TextRun::Kind::normal) {
      p.size = size;
      p.x = x;
      p.y = 0.0f;
      x += metrics.width(r.text, size);
    } else {
      p.size = kScriptScale * size;
      const float w = metrics.width(r.text, p.size);
      p.x = r.stacked ? script_start : x;
      p.y = r.kind == TextRun::Kind::subscript ? kSubscriptDrop * size : -kSuperscriptRise * size;
      if (r.stacked) {
        script_end = std::max(script_end, p.x + w);
        x = std::max(x, script_end);
      } else {
        script_start = x;
        script_end = x + w;
        x += w;
      }
      out.top = std::min(out.top, p.y);
      out.bottom = std::max(out.bottom, p.y + p.size);
    }
    out.runs.push_back(std::move(p));
  }
  out.width = x;
  return out;
}

}  // namespace riemlab::render
