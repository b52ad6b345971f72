// Text-level pieces shared by the JSON reader (json_parse*.cpp), the writer (json_write.cpp) and
// the values' paths (json_value.cpp). Internal to engine/io: users include engine/io/json.hpp.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace riemlab::json::text {

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
inline unsigned char byte(char c) { return static_cast<unsigned char>(c); }

// Lower-case hexadecimal, zero-padded to `width` digits.
std::string hex(unsigned value, int width);

// The shortest text that reads back to exactly x ("0.1", "1e-300", "nan"), for messages.
std::string format_number(double x);

// s as a JSON string literal ("odd \"key\""), for paths.
std::string quoted(std::string_view s);

// Length of the well-formed UTF-8 sequence starting at s[i] (a byte >= 0x80), or 0 if it is
// malformed: a stray continuation byte, a truncated sequence, an overlong form, a surrogate or a
// code point above U+10FFFF (the table of well-formed sequences in the Unicode standard, 3.9).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i);

}  // namespace riemlab::json::text
