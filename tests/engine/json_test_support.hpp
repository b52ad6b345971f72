// What the tests of riemlab::json share (test_json.cpp, test_json_parse.cpp): the message of an
// exception a call throws, the message of a parse, a double's bits, a temporary folder.
#pragma once

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/io/json.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/temp_dir.hpp"

namespace riemlab::json_test {

namespace fs = std::filesystem;

using test::error_of;

inline std::string parse_error(std::string_view text, std::string source = "<string>") {
  return error_of<json::ParseError>([&] { json::parse(text, source); });
}

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// A temporary folder for the files the tests write.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("json") {}
};

}  // namespace riemlab::json_test
