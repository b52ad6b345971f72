// What the tests of riemlab::json share (test_json.cpp, test_json_parse.cpp): the message of an
// exception a call throws, the message of a parse, a double's bits, a temporary folder.
#pragma once

#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/io/json.hpp"

namespace riemlab::json_test {

namespace fs = std::filesystem;

// The what() of the exception of type E thrown by f, or a note that none was thrown.
template <class E, class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

inline std::string parse_error(std::string_view text, std::string source = "<string>") {
  return error_of<json::ParseError>([&] { json::parse(text, source); });
}

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// A fresh folder under the system's temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("riemlab_test_json_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace riemlab::json_test
