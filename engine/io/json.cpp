// riemlab::json: a strict recursive-descent JSON parser, a writer, and file helpers.
//
// The parser works on the whole text at once and reports errors by byte offset, which is turned
// into line and column only when an error is thrown. Numbers go through std::from_chars and
// std::to_chars, which round trip every double exactly and ignore the locale.
#include "engine/io/json.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <unordered_set>

namespace riemlab::json {

namespace {

constexpr int kMaxDepth = 512;
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
unsigned char byte(char c) { return static_cast<unsigned char>(c); }

const char* type_name(Value::Type t) {
  switch (t) {
    case Value::Type::Null: return "null";
    case Value::Type::Bool: return "a boolean";
    case Value::Type::Number: return "a number";
    case Value::Type::String: return "a string";
    case Value::Type::Array: return "an array";
    case Value::Type::Object: return "an object";
  }
  return "?";
}

// "1 element", "3 elements".
std::string count(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// Lower-case hexadecimal, zero-padded to `width` digits.
std::string hex(unsigned value, int width) {
  char digits[8];
  const auto end = std::to_chars(digits, digits + sizeof digits, value, 16).ptr;
  std::string s(digits, end);
  if (static_cast<int>(s.size()) < width) s.insert(0, width - s.size(), '0');
  return s;
}

// The shortest text that reads back to exactly x ("0.1", "1e-300", "-0", "3").
std::string format_number(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

// Appends s as a JSON string literal. Only '"', '\' and control characters are escaped; other
// bytes, UTF-8 included, are copied as they are.
void append_quoted(std::string& out, std::string_view s) {
  out += '"';
  std::size_t run = 0;  // start of the bytes not yet copied
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = byte(s[i]);
    if (c >= 0x20 && c != '"' && c != '\\') continue;
    out.append(s.substr(run, i - run));
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: out += "\\u" + hex(c, 4);
    }
    run = i + 1;
  }
  out.append(s.substr(run));
  out += '"';
}

// A key that can be written in a path as ".key": letters, digits, '_' and '-'.
bool is_plain_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return is_alpha(c) || is_digit(c) || c == '_' || c == '-';
  });
}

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
      if (const std::size_t n = utf8_sequence_length(text_, pos_))
        return "'" + std::string(text_.substr(pos_, n)) + "'";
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

// Appends v as JSON text; `indent` < 0 writes one compact line.
void write_value(std::string& out, const Value& v, int indent, int depth) {
  const auto newline = [&](int level) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(level) * static_cast<std::size_t>(indent), ' ');
  };
  switch (v.type()) {
    case Value::Type::Null: out += "null"; break;
    case Value::Type::Bool: out += v.as_bool() ? "true" : "false"; break;
    case Value::Type::String: append_quoted(out, v.as_string()); break;
    case Value::Type::Number:
      if (!std::isfinite(v.as_number()))
        throw std::domain_error(v.path() + ": JSON cannot hold the non-finite number " +
                                format_number(v.as_number()));
      out += format_number(v.as_number());
      break;
    case Value::Type::Array:
      out += '[';
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += ',';
        newline(depth + 1);
        write_value(out, v.as_array()[i], indent, depth + 1);
      }
      if (v.size() > 0) newline(depth);
      out += ']';
      break;
    case Value::Type::Object:
      out += '{';
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += ',';
        newline(depth + 1);
        append_quoted(out, v.as_object()[i].first);
        out += indent >= 0 ? ": " : ":";
        write_value(out, v.as_object()[i].second, indent, depth + 1);
      }
      if (v.size() > 0) newline(depth);
      out += '}';
      break;
  }
}

std::string os_reason(int error) { return std::generic_category().message(error); }

// Writes all of `data`, retrying after partial writes and signals. Returns 0 or an errno value.
int write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

ParseError::ParseError(const std::string& source, std::size_t at_line, std::size_t at_column,
                       const std::string& message)
    : Error(source + ":" + std::to_string(at_line) + ":" + std::to_string(at_column) + ": " +
            message),
      line(at_line),
      column(at_column) {}

// ---- Value ----------------------------------------------------------------------------------

Value::Value(Array a) : data_(std::move(a)) { assign_paths("<root>", true); }
Value::Value(Object o) : data_(std::move(o)) { assign_paths("<root>", true); }

template <class T>
const T& Value::get(const char* expected) const {
  if (const T* p = std::get_if<T>(&data_)) return *p;
  type_error(expected);
}

void Value::type_error(const std::string& expected) const {
  throw TypeError(path_ + ": expected " + expected + ", found " + type_name(type()));
}

// Paths are built with one allocation each: a parsed document has one per value.
std::string Value::child_path(std::string_view key) const {
  const std::string_view parent = is_root_ ? std::string_view() : std::string_view(path_);
  std::string p;
  if (is_plain_key(key)) {
    p.reserve(parent.size() + 1 + key.size());
    p += parent;
    if (!is_root_) p += '.';
    p += key;
  } else {
    p += parent;
    p += '[';
    append_quoted(p, key);
    p += ']';
  }
  return p;
}

std::string Value::child_path(std::size_t index) const {
  char digits[24];
  char* const end = std::to_chars(digits, digits + sizeof digits, index).ptr;
  std::string p;
  p.reserve((is_root_ ? 0 : path_.size()) + static_cast<std::size_t>(end - digits) + 2);
  if (!is_root_) p += path_;
  p += '[';
  p.append(digits, static_cast<std::size_t>(end - digits));
  p += ']';
  return p;
}

void Value::assign_paths(std::string path, bool is_root) {
  path_ = std::move(path);
  is_root_ = is_root;
  if (auto* items = std::get_if<Array>(&data_)) {
    for (std::size_t i = 0; i < items->size(); ++i) (*items)[i].assign_paths(child_path(i), false);
  } else if (auto* members = std::get_if<Object>(&data_)) {
    for (auto& [key, member] : *members) member.assign_paths(child_path(key), false);
  }
}

bool Value::as_bool() const { return get<bool>("a boolean"); }
double Value::as_number() const { return get<double>("a number"); }
const std::string& Value::as_string() const { return get<std::string>("a string"); }
const Value::Array& Value::as_array() const { return get<Array>("an array"); }
const Value::Object& Value::as_object() const { return get<Object>("an object"); }
Value::Array& Value::as_array() { return const_cast<Array&>(std::as_const(*this).as_array()); }
Value::Object& Value::as_object() { return const_cast<Object&>(std::as_const(*this).as_object()); }

const Value* Value::find(std::string_view key) const {
  for (const auto& [k, v] : as_object())
    if (k == key) return &v;
  return nullptr;
}

const Value& Value::operator[](std::string_view key) const {
  const Value* v = find(key);
  if (v == nullptr) throw TypeError(path_ + ": missing key '" + std::string(key) + "'");
  return *v;
}

Value& Value::operator[](std::string_view key) {
  return const_cast<Value&>(std::as_const(*this)[key]);
}

const Value& Value::at(std::size_t i) const {
  const Array& items = as_array();
  if (i >= items.size())
    throw TypeError(path_ + ": index " + std::to_string(i) + " is out of range for an array of " +
                    count(items.size(), "element"));
  return items[i];
}

Value& Value::at(std::size_t i) { return const_cast<Value&>(std::as_const(*this).at(i)); }

std::size_t Value::size() const {
  if (const auto* items = std::get_if<Array>(&data_)) return items->size();
  if (const auto* members = std::get_if<Object>(&data_)) return members->size();
  type_error("an array or an object");
}

Value& Value::set(std::string key, Value v) {
  if (is_null()) data_ = Object{};
  Object& members = as_object();
  v.assign_paths(child_path(key), false);
  for (auto& [k, member] : members) {
    if (k == key) {
      member = std::move(v);
      return *this;
    }
  }
  members.emplace_back(std::move(key), std::move(v));
  return *this;
}

Value& Value::push_back(Value v) {
  if (is_null()) data_ = Array{};
  Array& items = as_array();
  v.assign_paths(child_path(items.size()), false);
  items.push_back(std::move(v));
  return *this;
}

double Value::number() const { return as_number(); }

int Value::integer() const {
  const double x = number();
  constexpr double lowest = std::numeric_limits<int>::min();
  constexpr double highest = std::numeric_limits<int>::max();
  const bool integral = x == std::trunc(x);
  if (!integral || x < lowest || x > highest)
    throw TypeError(path_ + ": expected an integer" + (integral ? " that fits an int" : "") +
                    ", found " + format_number(x));
  return static_cast<int>(x);
}

std::string Value::string() const { return as_string(); }

std::vector<double> Value::numbers() const {
  const Array& items = get<Array>("an array of numbers");
  std::vector<double> xs;
  xs.reserve(items.size());
  for (const Value& item : items) xs.push_back(item.number());
  return xs;
}

std::vector<double> Value::numbers(std::size_t expected_size) const {
  const std::size_t n = get<Array>("an array of numbers").size();
  if (n != expected_size)
    throw TypeError(path_ + ": expected an array of " + count(expected_size, "number") +
                    ", found " + count(n, "element"));
  return numbers();
}

std::vector<std::vector<double>> Value::matrix() const {
  const Array& rows = get<Array>("an array of rows of numbers");
  std::vector<std::vector<double>> m;
  m.reserve(rows.size());
  for (const Value& row : rows) {
    m.push_back(row.numbers());
    if (m.back().size() != m.front().size())
      throw TypeError(row.path_ + ": expected a row of " + count(m.front().size(), "number") +
                      " like row 0, found " + std::to_string(m.back().size()));
  }
  return m;
}

double Value::number_or(std::string_view key, double fallback) const {
  const Value* v = find(key);
  return v != nullptr ? v->number() : fallback;
}

std::string Value::string_or(std::string_view key, std::string fallback) const {
  const Value* v = find(key);
  return v != nullptr ? v->string() : std::move(fallback);
}

bool Value::bool_or(std::string_view key, bool fallback) const {
  const Value* v = find(key);
  return v != nullptr ? v->as_bool() : fallback;
}

bool operator==(const Value& a, const Value& b) { return a.data_ == b.data_; }

// ---- Parsing and writing --------------------------------------------------------------------

Value parse(std::string_view text, std::string source_name) {
  Value root = Parser(text, source_name).parse_document();
  root.assign_paths(std::move(source_name), true);
  return root;
}

Value parse_file(const std::string& path) { return parse(read_text_file(path), path); }

std::string dump(const Value& v, int indent) {
  std::string out;
  write_value(out, v, indent, 0);
  return out;
}

// ---- Files ----------------------------------------------------------------------------------

std::string read_text_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open '" + path + "' for reading: " + os_reason(errno));
  // Read in chunks into a buffer sized from fstat; the size is only a hint (files can change).
  struct stat info {};
  const bool sized = ::fstat(fd, &info) == 0 && info.st_size > 0;
  std::string text(sized ? static_cast<std::size_t>(info.st_size) + 1 : std::size_t{1} << 16, '\0');
  std::size_t used = 0;
  while (true) {
    if (used == text.size()) text.resize(2 * text.size());
    const ssize_t n = ::read(fd, text.data() + used, text.size() - used);
    if (n > 0) {
      used += static_cast<std::size_t>(n);
    } else if (n == 0) {
      break;
    } else if (errno != EINTR) {
      const int error = errno;
      ::close(fd);
      throw IoError("cannot read '" + path + "': " + os_reason(error));
    }
  }
  ::close(fd);
  text.resize(used);
  return text;
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError("cannot open '" + temporary + "' for writing: " + os_reason(errno));
  int error = write_all(fd, contents);
  if (error == 0 && ::fsync(fd) != 0) error = errno;  // on disk before it takes the final name
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    throw IoError("cannot write '" + temporary + "': " + os_reason(error));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    error = errno;
    ::unlink(temporary.c_str());
    throw IoError("cannot rename '" + temporary + "' to '" + path + "': " + os_reason(error));
  }
}

}  // namespace riemlab::json
