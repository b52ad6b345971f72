// The messages of the JSON reader's parse errors. nlohmann-json finds the error and reports how
// far it had read and a message of its own; this turns that into the place the error is about
// (the start of the offending token, or the offending character) and a message that says what
// was expected and what was found there ("expected ',' or ']' after array element, found '2'").
// Internal to engine/io (json_parse.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace riemlab::json::detail {

struct ParseFault {
  std::size_t offset;  // byte offset into the text
  std::string message;
};

// `position` and `what` are nlohmann's: the number of characters its lexer had read (an attempt
// to read past the end counts as one), and its exception's message. `text` is what it parsed.
ParseFault explain_nlohmann_error(std::string_view text, std::size_t position, std::string_view what);

// The start of the token nlohmann's lexer was reading after `position` characters: the last
// token of `text` that starts before it (text.size() for the end of input).
std::size_t token_start(std::string_view text, std::size_t position);

// Line and column of byte `offset` of `text`, both from 1, the column in code points. A byte
// order mark at the start of `text` does not count as a column.
struct LineColumn {
  std::size_t line, column;
};
LineColumn line_and_column(std::string_view text, std::size_t offset);

}  // namespace riemlab::json::detail
