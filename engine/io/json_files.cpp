// riemlab::json, files: JSON documents read with a size limit (engine/io/input_file.hpp) and
// written atomically (engine/io/output_file.hpp), and errors placed in their file.
#include "engine/io/json.hpp"
#include "engine/io/output_file.hpp"

namespace riemlab::json {

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  return io::read_input_file(path, max_bytes, "a JSON file");
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  io::write_file_atomically(path, contents);
}

std::string located(const std::string& source, const std::exception& error) {
  const std::string what = error.what();
  if (what.starts_with(source + ":") || dynamic_cast<const FileError*>(&error) != nullptr)
    return what;  // already placed: a parse error, or a file error naming its file
  const auto* type_error = dynamic_cast<const TypeError*>(&error);
  if (type_error != nullptr && type_error->line > 0)
    return source + ":" + std::to_string(type_error->line) + ": " + what;
  return source + ": " + what;
}

}  // namespace riemlab::json
