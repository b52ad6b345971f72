// Tests of riemlab::json: round trips, strings, writing, paths and type errors, files, and the
// reference data file; its parse errors are in test_json_parse.cpp.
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
#include "tests/engine/json_test_support.hpp"

using riemlab::json::dump;
using riemlab::json::IoError;
using riemlab::json::parse;
using riemlab::json::parse_file;
using riemlab::json::ParseError;
using riemlab::json::TypeError;
using riemlab::json::Value;
namespace fs = std::filesystem;
using namespace riemlab::json_test;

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
