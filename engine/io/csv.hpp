// riemlab::csv: a small, strict reader for comma-separated numeric tables (demonstration data).
//
// Format: one record per line, fields separated by commas, surrounding spaces and tabs trimmed,
// no quoting (a field holding a quote character is an error). Lines that are empty or start with
// '#' are skipped (comments). The first other line is the header. Line endings "\n" or "\r\n";
// a UTF-8 byte order mark at the start is skipped.
// Every error names the source and the line (counting from 1): "data.csv:17: ...".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "engine/errors.hpp"

namespace riemlab::csv {

// Malformed input. what() is "<source>:<line>: <message>".
struct ParseError : DataError {
  ParseError(const std::string& source, std::size_t line, const std::string& message);
  std::string source;
  std::size_t line;
};

struct Row {
  std::size_t line = 0;             // line number in the source, from 1
  std::vector<std::string> fields;  // trimmed
};

struct Table {
  std::string source;               // file name (or "<string>") for messages
  std::size_t header_line = 0;
  std::vector<std::string> header;
  std::vector<Row> rows;            // every row has exactly header.size() fields

  // Throws ParseError naming the header's line unless the header is exactly `expected`.
  void require_header(const std::vector<std::string>& expected) const;

  // Field `column` of `row` as a finite number (the whole field must be a decimal or scientific
  // number; "nan", "inf", "1.5x" and "" are rejected). Throws ParseError naming the line, the
  // column and the text.
  double number(const Row& row, std::size_t column) const;

  // Field `column` of `row` as an integer (e.g. an identifier); throws ParseError like number().
  long long integer(const Row& row, std::size_t column) const;
};

// Parses a whole table. Throws ParseError for an empty table (no header), a quote character, or a
// row whose field count differs from the header's.
Table parse(std::string_view text, std::string source_name = "<string>");

// Reads (at most io::kMaxCsvBytes, engine/io/input_file.hpp) and parses a file; messages use the
// path as the source name. Throws FileError if the file cannot be read.
Table read_file(const std::string& path);

}  // namespace riemlab::csv
