// nlohmann-json's parse errors, restated. Its message has the form
//   "[json.exception.parse_error.101] parse error at line L, column C: syntax error while parsing
//    CONTEXT - unexpected TOKEN; expected WHAT"
// or, when its lexer rejected the token itself, "... - LEXER MESSAGE; last read: '...'[; expected
// WHAT]". Only the lexer's message and the "expected" part are used: where the error is and what
// was found there are read from the text, so the message can quote it exactly.
#include "engine/io/json_parse_error.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "engine/io/json_text.hpp"

namespace riemlab::json::detail {

namespace {

using text::byte;
using text::hex;
using text::is_alpha;
using text::is_digit;

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

bool is_whitespace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

std::size_t skip_whitespace(std::string_view s, std::size_t i) {
  while (i < s.size() && is_whitespace(s[i])) ++i;
  return i;
}

std::size_t skip_digits(std::string_view s, std::size_t i) {
  while (i < s.size() && is_digit(s[i])) ++i;
  return i;
}

// The end of the token starting at s[i] (not whitespace), cut as nlohmann's lexer cuts a text
// that is valid up to there: structural characters, strings, numbers (the JSON grammar, so "01"
// is "0" then "1"), the literals, and any other word or byte as one token.
std::size_t token_end(std::string_view s, std::size_t i) {
  if (i >= s.size()) return s.size();  // the end of the input
  const char c = s[i];
  if (std::string_view("[]{}:,").find(c) != std::string_view::npos) return i + 1;
  if (c == '"') {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (s[j] == '\\') ++j;
      else if (s[j] == '"') return j + 1;
    }
    return s.size();
  }
  if (c == '-' || is_digit(c)) {
    std::size_t j = i + (c == '-');
    j = (j < s.size() && s[j] == '0') ? j + 1 : skip_digits(s, j);
    if (j + 1 < s.size() && s[j] == '.' && is_digit(s[j + 1])) j = skip_digits(s, j + 1);
    if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
      if (k < s.size() && is_digit(s[k])) j = skip_digits(s, k);
    }
    return std::max(j, i + 1);
  }
  if (is_alpha(c)) {
    for (std::string_view literal : {"true", "false", "null"})
      if (s.substr(i).starts_with(literal)) return i + literal.size();
    std::size_t j = i;
    while (j < s.size() && (is_alpha(s[j]) || is_digit(s[j]))) ++j;
    return j;
  }
  return i + 1;
}

// The offending token, the container it is in ('[', '{', or 0 at the top level) and the token
// before it (its first character, 0 if none), found by cutting the text into tokens up to it.
struct Token {
  std::size_t start = 0;
  char container = 0;
  char previous = 0;
};

// The last token starting before `limit` whose first character `starts` accepts.
template <class Starts>
Token locate_token(std::string_view s, std::size_t limit, Starts starts) {
  Token token;
  std::string containers;
  char previous = 0;
  for (std::size_t i = skip_whitespace(s, 0); i < limit; i = skip_whitespace(s, i)) {
    if (i >= s.size()) {  // the end of the input, a token of its own, written '\0' to `starts`
      if (starts('\0')) token = {s.size(), containers.empty() ? '\0' : containers.back(), previous};
      break;
    }
    const char c = s[i];
    if (starts(c)) token = {i, containers.empty() ? '\0' : containers.back(), previous};
    if (c == '[' || c == '{') containers.push_back(c);
    if ((c == ']' || c == '}') && !containers.empty()) containers.pop_back();
    previous = c;
    i = token_end(s, i);
  }
  return token;
}

Token locate_token(std::string_view s, std::size_t limit) {
  return locate_token(s, limit, [](char) { return true; });
}

// What is at s[i], for "found ...": "end of input", "'x'", "'é'", "byte 0x01".
std::string found(std::string_view s, std::size_t i) {
  if (i >= s.size()) return "end of input";
  const unsigned char c = byte(s[i]);
  if (c == '/') return "'/' (JSON has no comments)";
  if (c >= 0x20 && c < 0x7F) return std::string{'\'', static_cast<char>(c), '\''};
  if (c >= 0x80) {
    if (const std::size_t n = text::utf8_sequence_length(s, i)) {
      std::string quoted(1, '\'');  // (built in steps: GCC 12 warns -Wrestrict on "'" + string)
      quoted.append(s.substr(i, n));
      quoted += '\'';
      return quoted;
    }
  }
  return "byte 0x" + hex(c, 2);
}

// Where a value was expected and a word stands, the whole word: "found 'NaN'", not "found 'N'".
std::string found_value(std::string_view s, std::size_t i) {
  if (i >= s.size() || !is_alpha(s[i])) return found(s, i);
  std::size_t j = i;
  while (j < s.size() && j - i < 32 && (is_alpha(s[j]) || is_digit(s[j]))) ++j;
  return "'" + std::string(s.substr(i, j - i)) + "'";
}

// What nlohmann's parser expected, from the end of its message.
enum class Expected { value, key, colon, array_next, object_next, end_of_input, unknown };

Expected expected_from(std::string_view what) {
  static constexpr std::array<std::pair<std::string_view, Expected>, 6> kEndings = {{
      {"; expected '[', '{', or a literal", Expected::value},
      {"; expected string literal", Expected::key},
      {"; expected ':'", Expected::colon},
      {"; expected ']'", Expected::array_next},
      {"; expected '}'", Expected::object_next},
      {"; expected end of input", Expected::end_of_input},
  }};
  for (const auto& [ending, expected] : kEndings)
    if (what.ends_with(ending)) return expected;
  return Expected::unknown;  // a lexer error where a value was expected has no "expected" part
}

// The parser's or the lexer's own words after " - ", before the "; last read: '...'" that quotes
// the input: "unexpected end of input", "invalid number; expected digit after '-'". Only these are
// searched, never the quote, which can hold any text (a string reading "number overflow").
std::string_view own_message(std::string_view what) {
  const std::size_t dash = what.find(" - ");
  if (dash == std::string_view::npos) return {};
  const std::string_view rest = what.substr(dash + 3);
  return rest.substr(0, rest.find("; last read: "));
}

// The lexer's own message ("invalid number; expected digit after '-'"), or empty for a token
// the lexer read but the parser did not expect ("unexpected ']'").
std::string_view lexer_message(std::string_view what) {
  const std::string_view own = own_message(what);
  return own.starts_with("unexpected ") ? std::string_view{} : own;
}

// The start of the sequence a UTF-8 error at s[stop] belongs to, in the string opening at s[open].
std::size_t utf8_fault(std::string_view s, std::size_t open, std::size_t stop) {
  for (std::size_t i = open + 1; i < stop;) {
    const unsigned char c = byte(s[i]);
    if (c == '\\') {
      i += 2;
    } else if (c < 0x80) {
      ++i;
    } else {
      const std::size_t n = text::utf8_sequence_length(s, i);
      if (n == 0 || i + n > stop) return i;
      i += n;
    }
  }
  return stop;
}

bool is_surrogate_escape(std::string_view s, std::size_t at, unsigned low, unsigned high) {
  if (at + 6 > s.size() || s[at] != '\\' || s[at + 1] != 'u') return false;
  unsigned value = 0;
  for (std::size_t k = at + 2; k < at + 6; ++k) {
    const char c = static_cast<char>(s[k] | 0x20);  // lower case, for letters
    if (!is_digit(s[k]) && !(c >= 'a' && c <= 'f')) return false;
    value = value * 16 + static_cast<unsigned>(is_digit(s[k]) ? s[k] - '0' : c - 'a' + 10);
  }
  return value >= low && value <= high;
}

// "unpaired surrogate \ud800" for the escape at s[at].
ParseFault unpaired_surrogate(std::string_view s, std::size_t at) {
  std::string digits(s.substr(at + 2, 4));
  for (char& c : digits) c = static_cast<char>(c | (is_alpha(c) ? 0x20 : 0));
  return {at, "unpaired surrogate \\u" + digits};
}

// A high surrogate not followed by a low one: nlohmann stops at the character after it
// (stop - 6), at the character after a following backslash (stop - 7), or at the end of a
// following \uXXXX that is not a low surrogate (stop - 11).
std::optional<std::size_t> high_surrogate_before(std::string_view s, std::size_t stop) {
  for (std::size_t back : {6, 7, 11})
    if (stop >= back && is_surrogate_escape(s, stop - back, 0xD800, 0xDBFF)) return stop - back;
  return std::nullopt;
}

// The message for a token the lexer rejected, if it is one a value (or a key) could start with.
std::optional<ParseFault> lexer_fault(std::string_view s, std::string_view lexer, std::size_t stop,
                                      const Token& token) {
  const auto at_stop = [&](const std::string& expected) {
    return ParseFault{stop, expected + ", found " + found(s, stop)};
  };
  if (lexer.starts_with("invalid number; expected digit after '-'"))
    return at_stop("expected a digit after '-'");
  if (lexer.starts_with("invalid number; expected digit after '.'"))
    return at_stop("expected a digit after the decimal point");
  if (lexer.starts_with("invalid number;")) return at_stop("expected a digit in the exponent");
  if (lexer.starts_with("invalid string: missing closing quote"))
    return ParseFault{token.start, "unterminated string"};
  if (lexer.starts_with("invalid string: control character"))
    return ParseFault{stop, "control character U+" + hex(byte(s[stop]), 4) +
                                " in string (it must be written as an escape)"};
  if (lexer.starts_with("invalid string: forbidden character after backslash"))
    return ParseFault{stop - 1, "invalid escape in string: '\\' followed by " + found(s, stop)};
  if (lexer.starts_with("invalid string: '\\u' must be followed by 4 hex digits"))
    return at_stop("expected 4 hexadecimal digits after \\u");
  if (lexer.starts_with("invalid string: surrogate U+DC00..U+DFFF must follow"))
    return unpaired_surrogate(s, stop - 5);
  if (lexer.starts_with("invalid string: surrogate U+D800..U+DBFF must be followed")) {
    if (const auto high = high_surrogate_before(s, stop)) return unpaired_surrogate(s, *high);
  }
  if (lexer.starts_with("invalid string: ill-formed UTF-8 byte")) {
    const std::size_t at = utf8_fault(s, token.start, stop);
    if (at < s.size())
      return ParseFault{at, "invalid UTF-8 in string (byte 0x" + hex(byte(s[at]), 2) + ")"};
  }
  return std::nullopt;  // "invalid literal": a token no value starts with, said below
}

// The token nlohmann's lexer was reading. A token it read whole ends at `position`. A token it
// rejected may have drawn in the next character (the ']' of "[1 -]", read to see that '-' has
// no digit), or the attempt to read past the end, which `position` counts like the end of input
// itself: its start is the last one at or before `stop` of a token of its kind.
Token offending_token(std::string_view s, std::size_t position, std::size_t stop,
                      std::string_view what, std::string_view lexer) {
  if (own_message(what).starts_with("unexpected end of input")) return locate_token(s, s.size() + 1);
  if (lexer.empty()) return locate_token(s, std::min(position, s.size()));
  if (lexer.starts_with("invalid number"))
    return locate_token(s, stop + 1, [](char c) { return c == '-' || is_digit(c); });
  if (lexer.starts_with("invalid string"))
    return locate_token(s, stop + 1, [](char c) { return c == '"'; });
  return locate_token(s, std::min(stop + 1, s.size()));  // an invalid literal
}

}  // namespace

std::size_t token_start(std::string_view text, std::size_t position) {
  return locate_token(text, position).start;
}

ParseFault explain_nlohmann_error(std::string_view s, std::size_t position, std::string_view what) {
  // The character the lexer stopped at; s.size() if it had tried to read past the end.
  const std::size_t stop = position == 0 ? 0 : std::min(position, s.size() + 1) - 1;
  const Expected expected = expected_from(what);
  const std::string_view lexer = lexer_message(what);
  const Token token = offending_token(s, position, stop, what, lexer);
  // A number out of a double's range (nlohmann's out_of_range.406, "number overflow parsing '...'").
  if (what.starts_with("[json.exception.out_of_range.406]")) {
    const std::size_t end = token_end(s, token.start);
    return {token.start, "number out of the range of a double: " +
                             std::string(s.substr(token.start, std::min<std::size_t>(end - token.start, 40)))};
  }
  const bool value_expected = expected == Expected::value || expected == Expected::unknown;
  const bool string_token = token.start < s.size() && s[token.start] == '"';
  if (!lexer.empty() && (value_expected || (expected == Expected::key && string_token))) {
    if (auto fault = lexer_fault(s, lexer, stop, token)) return *fault;
  }

  // A whole token in the wrong place. Two number tokens side by side are "0" and the digits
  // after it: nlohmann reads "01" as the number 0 followed by the number 1.
  const std::size_t at = token.start;
  if (at > 0 && at < s.size() && is_digit(s[at]) && is_digit(s[at - 1]))
    return {at - 1, "leading zeros are not allowed in numbers"};
  const char c = at < s.size() ? s[at] : '\0';
  const bool after_comma = token.previous == ',';
  switch (expected) {
    case Expected::value:
    case Expected::unknown:
      if (after_comma && c == ']' && token.container == '[')
        return {at, "expected a value, found ']' (JSON has no trailing commas)"};
      return {at, "expected a value, found " + found_value(s, at)};
    case Expected::key:
      if (after_comma && c == '}' && token.container == '{')
        return {at, "expected a string key, found '}' (JSON has no trailing commas)"};
      return {at, "expected a string key, found " + found(s, at)};
    case Expected::colon: return {at, "expected ':' after object key, found " + found(s, at)};
    case Expected::array_next:
      return {at, "expected ',' or ']' after array element, found " + found(s, at)};
    case Expected::object_next:
      return {at, "expected ',' or '}' after object member, found " + found(s, at)};
    case Expected::end_of_input:
      return {at, "expected end of input after the JSON value, found " + found(s, at)};
  }
  return {at, std::string(what)};
}

LineColumn line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  if (line_start == 0 && text.starts_with(kByteOrderMark)) line_start = kByteOrderMark.size();
  std::size_t column = 1;  // counts code points: every byte except UTF-8 continuation bytes
  for (std::size_t i = line_start; i < offset; ++i)
    if ((byte(text[i]) & 0xC0) != 0x80) ++column;
  return {line, column};
}

}  // namespace riemlab::json::detail
