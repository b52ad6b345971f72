// Tests of riemlab::json's parser: every error message names the source, line, column and what
// was wrong; mutated documents give a value or such an error; values know their line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "engine/io/json.hpp"
#include "tests/engine/json_test_support.hpp"

using riemlab::json::dump;
using riemlab::json::parse;
using riemlab::json::ParseError;
using riemlab::json::TypeError;
using riemlab::json::Value;
using namespace riemlab::json_test;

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

