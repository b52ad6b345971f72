// Text-level pieces shared by the JSON parser (json_parse.cpp), the writer (json_write.cpp) and
// the values' paths (json_value.cpp). Internal to engine/io: users include engine/io/json.hpp.
#pragma once

#include <string>
#include <string_view>

namespace riemlab::json::text {

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
inline unsigned char byte(char c) { return static_cast<unsigned char>(c); }

// Lower-case hexadecimal, zero-padded to `width` digits.
std::string hex(unsigned value, int width);

// The shortest text that reads back to exactly x ("0.1", "1e-300", "-0", "3").
std::string format_number(double x);

// Appends s as a JSON string literal. Only '"', '\' and control characters are escaped; other
// bytes, UTF-8 included, are copied as they are.
void append_quoted(std::string& out, std::string_view s);

}  // namespace riemlab::json::text
