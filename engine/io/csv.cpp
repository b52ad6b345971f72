#include "engine/io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "engine/io/input_file.hpp"

namespace riemlab::csv {

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_fields(std::string_view line, const std::string& source,
                                      std::size_t line_number) {
  if (line.find('"') != std::string_view::npos)
    throw ParseError(source, line_number, "quoted fields are not supported (found '\"')");
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.emplace_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

ParseError::ParseError(const std::string& source_name, std::size_t line_number,
                       const std::string& message)
    : DataError(source_name + ":" + std::to_string(line_number) + ": " + message),
      source(source_name),
      line(line_number) {}

void Table::require_header(const std::vector<std::string>& expected) const {
  if (header == expected) return;
  std::string want, got;
  for (const auto& h : expected) want += (want.empty() ? "" : ",") + h;
  for (const auto& h : header) got += (got.empty() ? "" : ",") + h;
  throw ParseError(source, header_line, "unexpected header '" + got + "' (expected '" + want + "')");
}

double Table::number(const Row& row, std::size_t column) const {
  const std::string& text = row.fields.at(column);
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  // from_chars does not take a leading '+'; accept it as the usual writers may emit it.
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
    throw ParseError(source, row.line, "column " + std::to_string(column + 1) + " (" +
                                           header.at(column) + "): " + quoted(text) +
                                           " is not a finite number");
  return value;
}

long long Table::integer(const Row& row, std::size_t column) const {
  const std::string& text = row.fields.at(column);
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    throw ParseError(source, row.line, "column " + std::to_string(column + 1) + " (" +
                                           header.at(column) + "): " + quoted(text) +
                                           " is not an integer");
  return value;
}

Table parse(std::string_view text, std::string source_name) {
  Table table;
  table.source = std::move(source_name);
  std::size_t line_number = 0;
  // Spreadsheet programs often start a UTF-8 CSV with a byte order mark; it is not part of the
  // header's first name.
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  std::size_t pos = text.starts_with(kByteOrderMark) ? kByteOrderMark.size() : 0;
  bool have_header = false;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    std::vector<std::string> fields = split_fields(line, table.source, line_number);
    if (!have_header) {
      table.header = std::move(fields);
      table.header_line = line_number;
      have_header = true;
      continue;
    }
    if (fields.size() != table.header.size())
      throw ParseError(table.source, line_number,
                       std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(table.header.size()));
    table.rows.push_back(Row{line_number, std::move(fields)});
  }
  if (!have_header) throw ParseError(table.source, std::max<std::size_t>(line_number, 1),
                                          "no header line (empty table)");
  return table;
}

Table read_file(const std::string& path) {
  return parse(io::read_input_file(path, io::kMaxCsvBytes, "a CSV file"), path);
}

}  // namespace riemlab::csv
