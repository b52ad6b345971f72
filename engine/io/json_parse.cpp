// riemlab::json, parsing: a strict recursive-descent parser (RFC 8259) over the whole text at
// once. Errors are found by byte offset, which is turned into line and column only when a
// ParseError is thrown. Numbers go through std::from_chars, which reads every double exactly and
// ignores the locale. Strings must be well-formed UTF-8; nesting is limited to kMaxDepth.
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_set>

#include "engine/io/json.hpp"
#include "engine/io/json_text.hpp"

namespace riemlab::json {

namespace {

using text::byte;
using text::hex;
using text::is_alpha;
using text::is_digit;

constexpr int kMaxDepth = 512;
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

void append_utf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
    return;
  }
  const int continuation_bytes = cp < 0x800 ? 1 : cp < 0x10000 ? 2 : 3;
  constexpr unsigned char lead[] = {0x00, 0xC0, 0xE0, 0xF0};
  out += static_cast<char>(lead[continuation_bytes] | (cp >> (6 * continuation_bytes)));
  for (int k = continuation_bytes - 1; k >= 0; --k)
    out += static_cast<char>(0x80 | ((cp >> (6 * k)) & 0x3F));
}

// Length of the well-formed UTF-8 sequence starting at s[i] (a byte >= 0x80), or 0 if it is
// malformed: a stray continuation byte, a truncated sequence, an overlong form, a surrogate or a
// code point above U+10FFFF (the table of well-formed sequences in the Unicode standard, 3.9).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const unsigned char lead = byte(s[i]);
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (s.size() - i < length) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned char c = byte(s[i + k]);
    if (c < (k == 1 ? low : 0x80) || c > (k == 1 ? high : 0xBF)) return 0;
  }
  return length;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  Value parse_document() {
    if (text_.starts_with(kByteOrderMark)) pos_ = kByteOrderMark.size();  // RFC 8259 allows this
    skip_whitespace();
    Value root = parse_value();
    skip_whitespace();
    if (!at_end()) fail("expected end of input after the JSON value, found " + found());
    return root;
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }

  void skip_whitespace() {
    while (!at_end() && (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\r' ||
                         text_[pos_] == '\t'))
      ++pos_;
  }

  std::size_t skip_digits() {
    const std::size_t start = pos_;
    while (is_digit(peek())) ++pos_;
    return pos_ - start;
  }

  // Describes what is at the current position, for "found ..." in messages.
  std::string found() const {
    if (at_end()) return "end of input";
    const unsigned char c = byte(text_[pos_]);
    if (c == '/') return "'/' (JSON has no comments)";
    if (c >= 0x20 && c < 0x7F) return std::string{'\'', static_cast<char>(c), '\''};
    if (c >= 0x80) {
      if (const std::size_t n = utf8_sequence_length(text_, pos_)) {
        std::string quoted(1, '\'');  // (built in steps: GCC 12 warns -Wrestrict on "'" + string)
        quoted.append(text_.substr(pos_, n));
        quoted += '\'';
        return quoted;
      }
    }
    return "byte 0x" + hex(c, 2);
  }

  [[noreturn]] void fail(const std::string& message) const { fail_at(pos_, message); }

  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
    std::size_t line = 1, line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    if (line_start == 0 && text_.starts_with(kByteOrderMark)) line_start = kByteOrderMark.size();
    std::size_t column = 1;  // counts code points: every byte except UTF-8 continuation bytes
    for (std::size_t i = line_start; i < offset; ++i)
      if ((byte(text_[i]) & 0xC0) != 0x80) ++column;
    throw ParseError(source_, line, column, message);
  }

  Value parse_value() {
    const char c = peek();
    if (c == '{') return parse_object();
    if (c == '[') return parse_array();
    if (c == '"') return Value(parse_string());
    if (c == '-' || is_digit(c)) return Value(parse_number());
    if (is_alpha(c)) return parse_literal();
    fail("expected a value, found " + found());
  }

  // The items of an array or an object: the opening bracket, then nothing or item (',' item)*,
  // then `close`. Counts the nesting depth, so that deep input fails instead of the stack.
  template <class ParseItem>
  void parse_items(char close, const char* item_name, ParseItem parse_item) {
    if (++depth_ > kMaxDepth)
      fail("nesting deeper than " + std::to_string(kMaxDepth) + " levels of arrays and objects");
    ++pos_;
    skip_whitespace();
    if (peek() != close) {
      while (true) {
        parse_item();
        skip_whitespace();
        if (peek() == close) break;
        if (peek() != ',')
          fail(std::string("expected ',' or '") + close + "' after " + item_name + ", found " +
               found());
        ++pos_;
        skip_whitespace();
        if (peek() == close)
          fail(std::string("expected ") + (close == '}' ? "a string key" : "a value") +
               ", found '" + close + "' (JSON has no trailing commas)");
      }
    }
    ++pos_;
    --depth_;
  }

  Value parse_object() {
    Value result{Value::Object{}};
    Value::Object& members = result.as_object();
    std::unordered_set<std::string> keys;  // filled only for large objects, see is_duplicate()
    parse_items('}', "object member", [&] {
      if (peek() != '"') fail("expected a string key, found " + found());
      const std::size_t key_start = pos_;
      std::string key = parse_string();
      if (is_duplicate(members, key, keys)) fail_at(key_start, "duplicate key '" + key + "'");
      skip_whitespace();
      if (peek() != ':') fail("expected ':' after object key, found " + found());
      ++pos_;
      skip_whitespace();
      Value member = parse_value();
      members.emplace_back(std::move(key), std::move(member));
    });
    return result;
  }

  Value parse_array() {
    Value result{Value::Array{}};
    Value::Array& items = result.as_array();
    parse_items(']', "array element", [&] { items.push_back(parse_value()); });
    return result;
  }

  // Duplicate keys are legal JSON but almost always a mistake in a hand-edited file. Small
  // objects are searched linearly; from 32 members on, the keys go into a hash set.
  static bool is_duplicate(const Value::Object& members, const std::string& key,
                           std::unordered_set<std::string>& keys) {
    constexpr std::size_t kLinearSearchLimit = 32;
    if (members.size() < kLinearSearchLimit)
      return std::any_of(members.begin(), members.end(),
                         [&](const auto& member) { return member.first == key; });
    if (keys.empty())
      for (const auto& member : members) keys.insert(member.first);
    return !keys.insert(key).second;
  }

  Value parse_literal() {
    const std::size_t start = pos_;
    while (is_alpha(peek()) || is_digit(peek())) ++pos_;
    const std::string_view word = text_.substr(start, pos_ - start);
    if (word == "true") return Value(true);
    if (word == "false") return Value(false);
    if (word == "null") return Value(nullptr);
    fail_at(start, "expected a value, found '" + std::string(word.substr(0, 32)) + "'");
  }

  double parse_number() {
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    const std::size_t integer_start = pos_;
    const std::size_t integer_digits = skip_digits();
    if (integer_digits == 0) fail("expected a digit after '-', found " + found());
    if (integer_digits > 1 && text_[integer_start] == '0')
      fail_at(integer_start, "leading zeros are not allowed in numbers");
    if (peek() == '.') {
      ++pos_;
      if (skip_digits() == 0) fail("expected a digit after the decimal point, found " + found());
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (skip_digits() == 0) fail("expected a digit in the exponent, found " + found());
    }
    const std::string_view literal = text_.substr(start, pos_ - start);
    const char* const end = literal.data() + literal.size();
    double value = 0.0;
    const auto [stop, error] = std::from_chars(literal.data(), end, value);
    if (error == std::errc::result_out_of_range)  // too large, or so small it would become 0
      fail_at(start, "number out of the range of a double: " + std::string(literal.substr(0, 40)));
    if (error != std::errc() || stop != end) fail_at(start, "invalid number");
    return value;
  }

  std::string parse_string() {
    const std::size_t open = pos_++;  // the opening quote
    std::string out;
    while (true) {
      // Copy the longest run of plain ASCII in one go.
      const std::size_t run = pos_;
      while (!at_end()) {
        const unsigned char c = byte(text_[pos_]);
        if (c == '"' || c == '\\' || c < 0x20 || c >= 0x80) break;
        ++pos_;
      }
      out.append(text_.substr(run, pos_ - run));
      if (at_end()) fail_at(open, "unterminated string");
      const unsigned char c = byte(text_[pos_]);
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (c == '\\') {
        parse_escape(out);
      } else if (c < 0x20) {
        fail("control character U+" + hex(c, 4) + " in string (it must be written as an escape)");
      } else {
        const std::size_t n = utf8_sequence_length(text_, pos_);
        if (n == 0) fail("invalid UTF-8 in string (byte 0x" + hex(c, 2) + ")");
        out.append(text_.substr(pos_, n));
        pos_ += n;
      }
    }
  }

  void parse_escape(std::string& out) {
    const std::size_t start = pos_++;  // the backslash
    const char c = peek();
    ++pos_;
    switch (c) {
      case '"': out += '"'; return;
      case '\\': out += '\\'; return;
      case '/': out += '/'; return;
      case 'b': out += '\b'; return;
      case 'f': out += '\f'; return;
      case 'n': out += '\n'; return;
      case 'r': out += '\r'; return;
      case 't': out += '\t'; return;
      case 'u': break;
      default:
        pos_ = start + 1;
        fail_at(start, "invalid escape in string: '\\' followed by " + found());
    }
    char32_t cp = parse_hex4();
    if (cp >= 0xD800 && cp <= 0xDBFF) {  // a high surrogate must be followed by a low one
      if (text_.substr(pos_, 2) != "\\u") fail_at(start, "unpaired surrogate \\u" + hex(cp, 4));
      pos_ += 2;
      const char32_t low = parse_hex4();
      if (low < 0xDC00 || low > 0xDFFF) fail_at(start, "unpaired surrogate \\u" + hex(cp, 4));
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
      fail_at(start, "unpaired surrogate \\u" + hex(cp, 4));
    }
    append_utf8(out, cp);
  }

  char32_t parse_hex4() {
    char32_t value = 0;
    for (int k = 0; k < 4; ++k, ++pos_) {
      const char c = static_cast<char>(peek() | 0x20);  // lower case, for letters
      if (!is_digit(peek()) && !(c >= 'a' && c <= 'f'))
        fail("expected 4 hexadecimal digits after \\u, found " + found());
      value = value * 16 + static_cast<char32_t>(is_digit(peek()) ? peek() - '0' : c - 'a' + 10);
    }
    return value;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Value parse(std::string_view text, std::string source_name) {
  Value root = Parser(text, source_name).parse_document();
  root.assign_paths(std::move(source_name), true);
  return root;
}

Value parse_file(const std::string& path) { return parse(read_text_file(path), path); }

}  // namespace riemlab::json
