// Tests of riemlab::json: round trips, strings, every error message, paths, files, and the
// reference data file.
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "engine/io/json.hpp"

using riemlab::json::dump;
using riemlab::json::IoError;
using riemlab::json::parse;
using riemlab::json::parse_file;
using riemlab::json::ParseError;
using riemlab::json::TypeError;
using riemlab::json::Value;
namespace fs = std::filesystem;

namespace {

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

std::string parse_error(std::string_view text, std::string source = "<string>") {
  return error_of<ParseError>([&] { parse(text, source); });
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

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

}  // namespace

TEST_CASE("numbers round trip bit for bit", "[json]") {
  const double special[] = {0.1,
                            1e-300,
                            -0.0,
                            0.0,
                            1.7976931348623157e308,
                            -1.7976931348623157e308,
                            std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::epsilon(),
                            1.0 / 3.0,
                            123456789012345678.0,
                            9007199254740993.0,
                            -2.5e-7,
                            1e21,
                            42.0};
  for (double x : special) {
    INFO("x = " << x);
    for (int indent : {-1, 2}) {
      const Value back = parse(dump(Value(x), indent));
      REQUIRE(back.is_number());
      CHECK(bits(back.as_number()) == bits(x));
    }
  }

  // Random bit patterns cover every exponent and mantissa shape.
  std::mt19937_64 rng(20170102);
  Value::Array many;
  for (int i = 0; i < 5000; ++i) {
    const double x = std::bit_cast<double>(rng());
    if (std::isfinite(x)) many.push_back(x);
  }
  const Value back = parse(dump(Value(many), -1));
  REQUIRE(back.size() == many.size());
  for (std::size_t i = 0; i < many.size(); ++i)
    REQUIRE(bits(back.at(i).as_number()) == bits(many[i].as_number()));
}

TEST_CASE("numbers are written in their shortest form", "[json]") {
  CHECK(dump(Value(0.1)) == "0.1");
  CHECK(dump(Value(3.0)) == "3");
  CHECK(dump(Value(100)) == "100");
  CHECK(dump(Value(-0.0)) == "-0.0");  // nlohmann's form; an integer 0 would lose the sign
  CHECK(dump(Value(1e-300)) == "1e-300");
  CHECK(dump(Value(1.7976931348623157e308)) == "1.7976931348623157e+308");
  CHECK(dump(Value(std::size_t{7})) == "7");
  CHECK(bits(parse("-0").as_number()) == bits(-0.0));
  CHECK(parse("1E2").as_number() == 100.0);
  CHECK(parse("-12.5e-1").as_number() == -1.25);
}

TEST_CASE("documents round trip structurally and keep member order", "[json]") {
  const std::string compact =
      R"({"z":[1,2.5,{"b":null}],"a":{},"d":[],"e":"x\ny","t":true,"f":false,"n":-0.125})";
  const Value doc = parse(compact);
  CHECK(dump(doc, -1) == compact);
  CHECK(parse(dump(doc)) == doc);
  CHECK(parse(dump(doc, 0)) == doc);
  CHECK(doc.as_object().front().first == "z");
  CHECK(dump(parse(R"({"a":[1,{"b":null}],"c":{}})")) ==
        "{\n  \"a\": [\n    1,\n    {\n      \"b\": null\n    }\n  ],\n  \"c\": {}\n}");
  CHECK(dump(parse(" [ ] "), 4) == "[]");

  // Equality compares contents, not paths; objects compare in order.
  CHECK(parse("[1, 2]", "a.json") == parse("[1,2]", "b.json"));
  CHECK(parse(R"({"a":1,"b":2})") != parse(R"({"b":2,"a":1})"));
  CHECK(Value(1) != Value(true));
  CHECK(Value() == Value(nullptr));
  CHECK(Value("1") != Value(1));
}

TEST_CASE("strings: escapes, unicode and UTF-8", "[json]") {
  CHECK(parse(R"("a\"b\\c\/d\b\f\n\r\t")").as_string() == "a\"b\\c/d\b\f\n\r\t");
  CHECK(parse(R"("\u00e9\u4E2D\ud83d\ude00")").as_string() ==
        "\xC3\xA9\xE4\xB8\xAD\xF0\x9F\x98\x80");
  CHECK(parse("\"\xC3\xA9\xE4\xB8\xAD\xF0\x9F\x98\x80\"").as_string() ==
        "\xC3\xA9\xE4\xB8\xAD\xF0\x9F\x98\x80");
  CHECK(parse(R"("\u0000")").as_string() == std::string(1, '\0'));

  const std::string escaped = R"("tab\there \"q\" \\ \u0001 )"
                              "\x7F\"";  // DEL is not a control character in JSON
  CHECK(dump(Value("tab\there \"q\" \\ \x01 \x7F")) == escaped);
  CHECK(dump(Value("\xC3\xA9")) == "\"\xC3\xA9\"");  // UTF-8 is written as it is

  std::string text;  // every ASCII character, then well-formed UTF-8 up to U+10FFFF
  for (int c = 0; c < 128; ++c) text += static_cast<char>(c);
  text += "\xC3\xA9\xF4\x8F\xBF\xBF";
  CHECK(parse(dump(Value(text))).as_string() == text);
}

TEST_CASE("parse errors name source, line, column and what was wrong", "[json]") {
  const std::string scene =
      "{\n"
      "  \"camera\": {\"azimuth\": 30},\n"
      "  \"b\": {\"c\":1]\n"
      "}\n";
  CHECK(parse_error(scene, "scene.json") ==
        "scene.json:3:14: expected ',' or '}' after object member, found ']'");
  // Columns count characters, not bytes.
  CHECK(parse_error("[\"\xC3\xA9\xC3\xA9\", 1\n 2]") ==
        "<string>:2:2: expected ',' or ']' after array element, found '2'");
  CHECK(parse_error("[\"\xC3\xA9\xC3\xA9\" 2]") ==
        "<string>:1:7: expected ',' or ']' after array element, found '2'");

  CHECK(parse_error("") == "<string>:1:1: expected a value, found end of input");
  CHECK(parse_error("  \n ") == "<string>:2:2: expected a value, found end of input");
  CHECK(parse_error("[1,]") ==
        "<string>:1:4: expected a value, found ']' (JSON has no trailing commas)");
  CHECK(parse_error("{\"a\":1,}") ==
        "<string>:1:8: expected a string key, found '}' (JSON has no trailing commas)");
  CHECK(parse_error("// note\n1") ==
        "<string>:1:1: expected a value, found '/' (JSON has no comments)");
  CHECK(parse_error("[1] x") ==
        "<string>:1:5: expected end of input after the JSON value, found 'x'");
  CHECK(parse_error("1 2") ==
        "<string>:1:3: expected end of input after the JSON value, found '2'");
  CHECK(parse_error("{1:2}") == "<string>:1:2: expected a string key, found '1'");
  CHECK(parse_error("{\"a\" 1}") == "<string>:1:6: expected ':' after object key, found '1'");
  CHECK(parse_error("{\"a\":1,\"a\":2}") == "<string>:1:8: duplicate key 'a'");
  CHECK(parse_error("[1 2]") == "<string>:1:4: expected ',' or ']' after array element, found '2'");
  CHECK(parse_error("[\x01]") == "<string>:1:2: expected a value, found byte 0x01");

  // Literals.
  CHECK(parse_error("NaN") == "<string>:1:1: expected a value, found 'NaN'");
  CHECK(parse_error("[-Infinity]") == "<string>:1:3: expected a digit after '-', found 'I'");
  CHECK(parse_error("tru") == "<string>:1:1: expected a value, found 'tru'");
  CHECK(parse_error("True") == "<string>:1:1: expected a value, found 'True'");
  CHECK(parse_error("'a'") == "<string>:1:1: expected a value, found '''");

  // Numbers.
  CHECK(parse_error("01") == "<string>:1:1: leading zeros are not allowed in numbers");
  CHECK(parse_error("-01") == "<string>:1:2: leading zeros are not allowed in numbers");
  CHECK(parse_error("+1") == "<string>:1:1: expected a value, found '+'");
  CHECK(parse_error(".5") == "<string>:1:1: expected a value, found '.'");
  CHECK(parse_error("1.") ==
        "<string>:1:3: expected a digit after the decimal point, found end of input");
  CHECK(parse_error("1.e5") == "<string>:1:3: expected a digit after the decimal point, found 'e'");
  CHECK(parse_error("1e+") == "<string>:1:4: expected a digit in the exponent, found end of input");
  CHECK(parse_error("-") == "<string>:1:2: expected a digit after '-', found end of input");
  CHECK(parse_error("[1e400]") == "<string>:1:2: number out of the range of a double: 1e400");
  CHECK(parse_error("-1e-400") == "<string>:1:1: number out of the range of a double: -1e-400");

  // Strings.
  CHECK(parse_error("\"abc") == "<string>:1:1: unterminated string");
  CHECK(parse_error("\"a\tb\"") ==
        "<string>:1:3: control character U+0009 in string (it must be written as an escape)");
  CHECK(parse_error("\"a\nb\"") ==
        "<string>:1:3: control character U+000a in string (it must be written as an escape)");
  CHECK(parse_error(R"("\x")") == R"(<string>:1:2: invalid escape in string: '\' followed by 'x')");
  CHECK(parse_error(R"("\u12g4")") ==
        R"(<string>:1:6: expected 4 hexadecimal digits after \u, found 'g')");
  CHECK(parse_error(R"("\ud800")") == R"(<string>:1:2: unpaired surrogate \ud800)");
  CHECK(parse_error(R"("\ud800\u0041")") == R"(<string>:1:2: unpaired surrogate \ud800)");
  CHECK(parse_error(R"("\udc00")") == R"(<string>:1:2: unpaired surrogate \udc00)");
  CHECK(parse_error("\"\xFF\"") == "<string>:1:2: invalid UTF-8 in string (byte 0xff)");
  CHECK(parse_error("\"\xC0\xAF\"") ==
        "<string>:1:2: invalid UTF-8 in string (byte 0xc0)");  // overlong
  CHECK(parse_error("\"\xED\xA0\x80\"") ==
        "<string>:1:2: invalid UTF-8 in string (byte 0xed)");  // surrogate
  CHECK(parse_error("\"\xE4\xB8\"") ==
        "<string>:1:2: invalid UTF-8 in string (byte 0xe4)");  // truncated

  // Duplicates are also found in large objects (which use a hash set).
  std::string big = "{";
  for (int i = 0; i < 100; ++i) big += "\"k" + std::to_string(i) + "\":" + std::to_string(i) + ",";
  CHECK_NOTHROW(parse(big + "\"k100\":0}"));
  CHECK(parse_error(big + "\"k42\":0}") ==
        "<string>:1:" + std::to_string(big.size() + 1) + ": duplicate key 'k42'");

  // A byte order mark is skipped and does not count as a column.
  CHECK(parse("\xEF\xBB\xBF[1]") == parse("[1]"));
  CHECK(parse_error("\xEF\xBB\xBF[1,]") ==
        "<string>:1:4: expected a value, found ']' (JSON has no trailing commas)");
}

TEST_CASE("parse errors: the cases nlohmann reports differently, restated", "[json]") {
  // A token where another was expected: what was found is quoted where it is.
  CHECK(parse_error("[1 -]") == "<string>:1:4: expected ',' or ']' after array element, found '-'");
  CHECK(parse_error("truex") ==
        "<string>:1:5: expected end of input after the JSON value, found 'x'");
  CHECK(parse_error("1-2") == "<string>:1:2: expected end of input after the JSON value, found '-'");
  CHECK(parse_error("[1,}") == "<string>:1:4: expected a value, found '}'");
  CHECK(parse_error("{\"a\":}") == "<string>:1:6: expected a value, found '}'");
  CHECK(parse_error("{-}") == "<string>:1:2: expected a string key, found '-'");
  CHECK(parse_error("{\"a\" \"b\x01\"}") ==
        "<string>:1:6: expected ':' after object key, found '\"'");
  CHECK(parse_error("[0123]") == "<string>:1:2: leading zeros are not allowed in numbers");
  CHECK(parse_error("{\"k\": [1, 2],\n \"k\": 3}") == "<string>:2:2: duplicate key 'k'");

  // Errors inside a string, in a key too.
  CHECK(parse_error("{\"a\x01\": 1}") ==
        "<string>:1:4: control character U+0001 in string (it must be written as an escape)");
  CHECK(parse_error(R"("\ud800\ud800")") == R"(<string>:1:2: unpaired surrogate \ud800)");
  CHECK(parse_error(R"(["x", "\uD800\\"])") == R"(<string>:1:8: unpaired surrogate \ud800)");
  CHECK(parse_error("\"\xE4") == "<string>:1:2: invalid UTF-8 in string (byte 0xe4)");
  CHECK(parse_error("\"\xC2\xA9\x80\"") == "<string>:1:3: invalid UTF-8 in string (byte 0x80)");
  CHECK(parse_error("\"\\") == "<string>:1:2: invalid escape in string: '\\' followed by end of input");

  // NUL bytes: nlohmann would take one for the end of the input.
  CHECK(parse_error(std::string("[1]\0", 4)) ==
        "<string>:1:4: expected end of input after the JSON value, found byte 0x00");
  CHECK(parse_error(std::string("[1,\0]", 5)) == "<string>:1:4: expected a value, found byte 0x00");
  CHECK(parse_error(std::string("\"a\0\"", 4)) ==
        "<string>:1:3: control character U+0000 in string (it must be written as an escape)");
  // One byte order mark is skipped, not two, nor a part of one.
  CHECK(parse_error("\xEF\xBB\xBF\xEF\xBB\xBF[1]") ==
        "<string>:1:1: expected a value, found '\xEF\xBB\xBF'");
  CHECK(parse_error("\xEF[1]") == "<string>:1:1: expected a value, found byte 0xef");

  // Numbers: the smallest subnormal reads, anything that would round to 0 does not.
  CHECK(bits(parse("4.9e-324").as_number()) == bits(std::numeric_limits<double>::denorm_min()));
  CHECK(parse_error("[0, 1e-330]") == "<string>:1:5: number out of the range of a double: 1e-330");
  CHECK(parse("[0.0, -0.0e5, 0e-400]").at(2).as_number() == 0.0);  // a zero is not an underflow
  CHECK(parse_error("123456789012345678901234567890e300") ==
        "<string>:1:1: number out of the range of a double: 123456789012345678901234567890e300");
  CHECK(parse("18446744073709551616").as_number() == 18446744073709551616.0);  // 2^64
  CHECK(bits(parse("-0").as_number()) == bits(-0.0));
  CHECK(bits(parse("[-0]").at(0).as_number()) == bits(-0.0));
}

TEST_CASE("mutated documents give a value or a ParseError placed inside the text", "[json]") {
  // Every byte flipped, dropped or doubled somewhere in a document that uses every construct:
  // never a crash or another exception, and the line and column always point into the text.
  const std::string seed =
      "{\"a\": [1, -2.5e-3, true, false, null],\n \"b\": {\"s\": \"x\\n\\u00e9\xC3\xA9\"},\n"
      " \"c\": [[], {}, 0, -0, 1E+2]}";
  std::mt19937 rng(11);
  const char bytes[] = {'"', '\\', '[', ']', '{', '}', ',', ':', '-', '0', '9', 'e', '.', ' ', '\n',
                        'u', 't', 'n', '\0', '\x01', '\xC3', '\xBF', '\xFF'};
  int errors = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = seed;
    for (int edits = 1 + static_cast<int>(rng() % 3); edits > 0; --edits) {
      const std::size_t at = rng() % text.size();
      const char b = bytes[rng() % sizeof bytes];
      switch (rng() % 3) {
        case 0: text[at] = b; break;
        case 1: text.erase(at, 1); break;
        default: text.insert(at, 1, b);
      }
    }
    try {
      const Value v = parse(text);
      CHECK(parse(dump(v)) == v);
    } catch (const ParseError& e) {
      ++errors;
      std::size_t lines = 1, longest = 0, current = 0;
      for (char c : text) {
        if (c == '\n') {
          ++lines;
          current = 0;
        } else {
          longest = std::max(longest, ++current);
        }
      }
      INFO(e.what());
      REQUIRE(e.line >= 1);
      REQUIRE(e.line <= lines);
      REQUIRE(e.column >= 1);
      REQUIRE(e.column <= longest + 1);
    }
  }
  CHECK(errors > 10000);
}

TEST_CASE("values know the line they start on", "[json]") {
  const Value doc = parse(
      "{\n"
      "  \"a\": 1,\n"
      "  \"b\": [2,\n"
      "        3],\n"
      "  \"c\": {\"d\": \"x\"}, \"e\": true\r\n"
      "}",
      "doc.json");
  CHECK(doc.line() == 1);
  CHECK(doc["a"].line() == 2);  // a number at the end of its line
  CHECK(doc["b"].line() == 3);
  CHECK(doc["b"].at(0).line() == 3);
  CHECK(doc["b"].at(1).line() == 4);
  CHECK(doc["c"].line() == 5);
  CHECK(doc["c"]["d"].line() == 5);
  CHECK(doc["e"].line() == 5);
  CHECK(parse("7").line() == 1);
  CHECK(Value(1.5).line() == 0);  // built in code

  // Type errors carry the line, and json::located() puts it beside the file's name.
  try {
    doc["b"].at(1).string();
    FAIL("no TypeError");
  } catch (const TypeError& e) {
    CHECK(e.line == 4);
    CHECK(riemlab::json::located("doc.json", e) == "doc.json:4: b[1]: expected a string, found a number");
  }
  CHECK(riemlab::json::located("doc.json", doc["c"].error("too short")) == "doc.json:5: c: too short");
  CHECK(riemlab::json::located("doc.json", std::runtime_error("boom")) == "doc.json: boom");
  const ParseError bad("doc.json", 3, 2, "bad");
  CHECK(riemlab::json::located("doc.json", bad) == "doc.json:3:2: bad");  // already placed
}

TEST_CASE("assigning to a member keeps its path, assigning to a root takes the other's", "[json]") {
  Value doc = parse(R"({"gaussians": [{"mean": [0, 0, 1], "covariance": [[1, 0], [0, 1]]}]})", "f.json");
  const Value replacement = parse("[[2, 0],\n [0, \"x\"]]", "events.json");
  Value& covariance = doc["gaussians"].at(0)["covariance"];
  covariance = replacement;
  CHECK(covariance.path() == "gaussians[0].covariance");
  CHECK(covariance.at(1).at(1).path() == "gaussians[0].covariance[1][1]");
  CHECK(covariance.at(1).at(1).line() == 0);  // not read from f.json
  CHECK(error_of<TypeError>([&] { covariance.matrix(); }) ==
        "gaussians[0].covariance[1][1]: expected a number, found a string");
  doc["gaussians"].at(0)["mean"] = Value::Array{1, 0, 0};  // built in code: "<root>" no more
  CHECK(doc["gaussians"].at(0)["mean"].at(2).path() == "gaussians[0].mean[2]");

  Value root;
  root = replacement;  // a root takes the other's path
  CHECK(root.path() == "events.json");
  CHECK(root.at(0).path() == "[0]");
  root = root.at(1);  // a member of itself
  CHECK(root == parse(R"([0, "x"])"));
  CHECK(root.path() == "[1]");
}

TEST_CASE("writing: integers, large numbers and strings that are not UTF-8", "[json]") {
  CHECK(dump(Value(9007199254740992.0)) == "9007199254740992");
  CHECK(dump(Value(-42.0)) == "-42");
  CHECK(dump(Value(1e21)) == "1e+21");
  CHECK(dump(Value(123456789012345678.0)) == "1.2345678901234568e+17");
  Value doc;
  doc.set("files", Value::Array{"ok", "caf\xE9"});  // Latin-1, not UTF-8
  CHECK(error_of<std::domain_error>([&] { dump(doc); }) ==
        "files[1]: a string that is not valid UTF-8 cannot be written as JSON");
}

TEST_CASE("nesting deeper than 512 levels is an error, not a stack overflow", "[json]") {
  const auto nested = [](int depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  CHECK_NOTHROW(parse(nested(512)));
  CHECK(parse_error(nested(513)) ==
        "<string>:1:513: nesting deeper than 512 levels of arrays and objects");
  CHECK(parse_error(std::string(1'000'000, '[')) ==
        "<string>:1:513: nesting deeper than 512 levels of arrays and objects");
  std::string objects;
  for (int i = 0; i < 600; ++i) objects += "{\"a\":";
  CHECK(parse_error(objects).find(": nesting deeper than 512 levels") != std::string::npos);
}

TEST_CASE("type errors name the path and the expected and actual types", "[json]") {
  const char* const scene = R"({
    "camera": {"azimuth": "north", "distance": 2.5, "fov": 45, "far": 1e10, "ortho": false},
    "gaussians": [{"mean": [0, 0]}, {"mean": [1, 2, 3]}, {"mean": [1, 2], "sigma": [[1, 0], [0]]}],
    "weights": [0.5, "0.5"],
    "name": "demo",
    "odd key": {"x": null}
  })";
  const Value doc = parse(scene, "scene.json");
  const Value& camera = doc["camera"];
  const auto type_error = [](auto f) { return error_of<TypeError>(f); };

  CHECK(doc.path() == "scene.json");
  CHECK(camera.path() == "camera");
  CHECK(doc["gaussians"].at(2)["mean"].path() == "gaussians[2].mean");
  CHECK(doc["odd key"]["x"].path() == "[\"odd key\"].x");

  CHECK(type_error([&] { camera["azimuth"].number(); }) ==
        "camera.azimuth: expected a number, found a string");
  CHECK(type_error([&] { doc["name"].as_array(); }) == "name: expected an array, found a string");
  CHECK(type_error([&] { doc["odd key"]["x"].as_bool(); }) ==
        "[\"odd key\"].x: expected a boolean, found null");
  CHECK(type_error([&] { camera["ortho"].string(); }) ==
        "camera.ortho: expected a string, found a boolean");
  CHECK(type_error([&] { doc["nope"]; }) == "scene.json: missing key 'nope'");
  CHECK(type_error([&] { camera["elevation"]; }) == "camera: missing key 'elevation'");
  CHECK(type_error([&] { doc["name"]["x"]; }) == "name: expected an object, found a string");
  CHECK(type_error([&] { doc["gaussians"].at(3); }) ==
        "gaussians: index 3 is out of range for an array of 3 elements");
  CHECK(type_error([&] { camera.at(0); }) == "camera: expected an array, found an object");
  CHECK(type_error([&] { camera["fov"].size(); }) ==
        "camera.fov: expected an array or an object, found a number");

  // Integers.
  CHECK(camera["fov"].integer() == 45);
  CHECK(type_error([&] { camera["distance"].integer(); }) ==
        "camera.distance: expected an integer, found 2.5");
  CHECK(type_error([&] { camera["far"].integer(); }) ==
        "camera.far: expected an integer that fits an int, found 1e+10");

  // Arrays of numbers and matrices.
  CHECK(doc["gaussians"].at(1)["mean"].numbers(3) == std::vector<double>{1, 2, 3});
  CHECK(type_error([&] { doc["gaussians"].at(2)["mean"].numbers(3); }) ==
        "gaussians[2].mean: expected an array of 3 numbers, found 2 elements");
  CHECK(type_error([&] { doc["weights"].numbers(); }) ==
        "weights[1]: expected a number, found a string");
  CHECK(type_error([&] { doc["name"].numbers(); }) ==
        "name: expected an array of numbers, found a string");
  CHECK(type_error([&] { doc["gaussians"].at(2)["sigma"].matrix(); }) ==
        "gaussians[2].sigma[1]: expected a row of 2 numbers like row 0, found 1");
  CHECK(type_error([&] { doc["gaussians"].matrix(); }) ==
        "gaussians[0]: expected an array of numbers, found an object");
  CHECK(parse("[[1, 2], [3, 4]]").matrix() == std::vector<std::vector<double>>{{1, 2}, {3, 4}});
  CHECK(parse("[]").matrix().empty());

  // Optional members.
  CHECK(camera.number_or("fov", 60) == 45);
  CHECK(camera.number_or("zoom", 1.5) == 1.5);
  CHECK(camera.bool_or("ortho", true) == false);
  CHECK(camera.bool_or("grid", true) == true);
  CHECK(doc.string_or("name", "x") == "demo");
  CHECK(doc.string_or("title", "untitled") == "untitled");
  CHECK(type_error([&] { camera.number_or("azimuth", 0); }) ==
        "camera.azimuth: expected a number, found a string");
  CHECK(type_error([&] { doc["name"].contains("x"); }) ==
        "name: expected an object, found a string");
  CHECK(camera.contains("fov"));
  CHECK(!camera.contains("zoom"));
  CHECK(camera.find("zoom") == nullptr);
  CHECK(camera.find("fov")->number() == 45);
}

TEST_CASE("building values by hand", "[json]") {
  Value doc;
  doc.set("a", 1).set("b", Value::Array{1, "two", nullptr}).set("c", Value::Object{{"x", true}});
  doc.set("a", "replaced");  // keeps its position
  CHECK(dump(doc, -1) == R"({"a":"replaced","b":[1,"two",null],"c":{"x":true}})");
  CHECK(doc["b"].at(1).path() == "b[1]");
  CHECK(doc["c"]["x"].path() == "c.x");
  CHECK(doc.size() == 3);

  Value list;
  list.push_back(1.5).push_back(Value::Object{{"k", Value()}});
  CHECK(list.is_array());
  CHECK(list.at(1)["k"].path() == "[1].k");
  CHECK(Value(Value::Object{{"deep", Value::Array{Value::Object{{"z", 1}}}}}).path() == "<root>");
  const Value literal = Value::Object{{"deep", Value::Array{Value::Object{{"z", "s"}}}}};
  CHECK(error_of<TypeError>([&] { literal["deep"].at(0)["z"].number(); }) ==
        "deep[0].z: expected a number, found a string");

  doc["c"].set("y", 2);  // mutable access
  CHECK(doc["c"]["y"].integer() == 2);
  CHECK(error_of<TypeError>([&] { Value(2.0).set("k", 1); }) ==
        "<root>: expected an object, found a number");
  CHECK(error_of<TypeError>([&] { Value("s").push_back(1); }) ==
        "<root>: expected an array, found a string");
}

TEST_CASE("non-finite numbers cannot be written", "[json]") {
  Value doc;
  doc.set("camera", Value::Object{{"azimuth", std::nan("")}});
  CHECK(error_of<std::domain_error>([&] { dump(doc); }) ==
        "camera.azimuth: JSON cannot hold the non-finite number nan");
  CHECK(error_of<std::domain_error>([&] { dump(Value(-HUGE_VAL)); }) ==
        "<root>: JSON cannot hold the non-finite number -inf");
}

TEST_CASE("files: atomic writes, reads and their errors", "[json]") {
  using riemlab::json::read_text_file;
  using riemlab::json::write_file_atomically;
  const TempDir dir;
  const std::string path = dir.file("model.json");
  const auto files_in_dir = [&] {
    return std::distance(fs::directory_iterator(dir.path), fs::directory_iterator());
  };

  write_file_atomically(path, "{\"a\": 1}\n");
  CHECK(read_text_file(path) == "{\"a\": 1}\n");
  CHECK(files_in_dir() == 1);  // no temporary file left
  write_file_atomically(path, dump(Value::Object{{"a", 2}}));  // replaces
  CHECK(parse_file(path)["a"].integer() == 2);
  CHECK(parse_file(path).path() == path);
  CHECK(files_in_dir() == 1);

  // Errors name the file and the reason.
  const std::string enoent = std::strerror(ENOENT);
  const std::string missing = dir.file("missing.json");
  CHECK(error_of<IoError>([&] { parse_file(missing); }) == "cannot read " + missing + ": " + enoent);
  CHECK(error_of<IoError>([&] { read_text_file(dir.path.string()); }) ==
        "cannot read " + dir.path.string() + ": it is a directory, not a regular file");
  CHECK(error_of<IoError>([&] { read_text_file(path, 4); }) ==
        "cannot read " + path + ": it has 12 bytes, more than the 4 bytes allowed for a JSON file");
  const std::string nowhere = dir.file("no/such/folder/x.json");
  CHECK(error_of<IoError>([&] { write_file_atomically(nowhere, "{}"); }) ==
        "cannot write " + nowhere + ": " + enoent);
  // A folder is not replaced by a file: refused before anything is written.
  fs::create_directories(dir.path / "folder" / "inside");
  CHECK(error_of<IoError>([&] { write_file_atomically(dir.file("folder"), "{}"); }) ==
        "cannot write " + dir.file("folder") +
            ": it is a directory, not a regular file, and riemlab replaces only regular files");
  CHECK(fs::is_directory(dir.file("folder") + "/inside"));
  CHECK(files_in_dir() == 2);

  write_file_atomically(dir.file("bad.json"), "{\n  \"a\": 1,\n}\n");
  CHECK(error_of<ParseError>([&] { parse_file(dir.file("bad.json")); }) ==
        dir.file("bad.json") +
            ":3:1: expected a string key, found '}' (JSON has no trailing commas)");
}

TEST_CASE("the reference statistics file parses", "[json][reference]") {
  const std::string path = std::string(RIEMLAB_REFERENCE_DIR) + "/statistics.json";
  const Value doc = parse_file(path);
  CHECK(doc.path() == path);
  CHECK(doc["seed"].integer() == 20170102);
  CHECK(doc["tight_tolerance_norm_delta"].number() == 1e-12);
  const Value& first = doc["gaussian_logpdf"]["S2"]["cases"].at(0);
  CHECK(first.path() == "gaussian_logpdf.S2.cases[0]");
  const std::vector<double> mu = first["mu"].numbers(3);
  CHECK(mu[0] == -0.58870978991578);
  CHECK(first["sigma"].matrix().size() == 2);
  CHECK(doc.contains("em_R1xS2"));
  CHECK(parse(dump(doc, -1)) == doc);
}
