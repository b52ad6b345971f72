// riemlab::json, writing: JSON text from a Value (dump), compact or indented. Numbers go through
// std::to_chars, which writes the shortest text that reads back to the same double and ignores
// the locale; non-finite numbers, which JSON cannot hold, are an error naming the value's path.
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "engine/io/json.hpp"
#include "engine/io/json_text.hpp"

namespace riemlab::json {

namespace text {

std::string hex(unsigned value, int width) {
  char digits[8];
  const auto end = std::to_chars(digits, digits + sizeof digits, value, 16).ptr;
  std::string s(digits, end);
  if (static_cast<int>(s.size()) < width) s.insert(0, width - s.size(), '0');
  return s;
}

std::string format_number(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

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

}  // namespace text

namespace {

using text::append_quoted;
using text::format_number;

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

}  // namespace

std::string dump(const Value& v, int indent) {
  std::string out;
  write_value(out, v, indent, 0);
  return out;
}

}  // namespace riemlab::json
