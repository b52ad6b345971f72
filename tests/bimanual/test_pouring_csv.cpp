// Reading and writing bimanual demonstrations as CSV: round trip, the committed asset, and every
// kind of bad input failing with its line.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "engine/bimanual/pouring_csv.hpp"
#include "engine/bimanual/pouring_generator.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/json.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::bimanual;

namespace {

const std::string kHeader =
    "demo,location,t,xL1,xL2,xL3,qLw,qLx,qLy,qLz,xR1,xR2,xR3,qRw,qRx,qRy,qRz\n";
const std::string kRow0 = "0,2,0.0,0.6,0.3,0.1,1,0,0,0,0.6,-0.3,0.15,0.70710678,0,0.70710678,0\n";
const std::string kRow1 = "0,2,0.1,0.6,0.29,0.1,1,0,0,0,0.6,-0.29,0.16,0.70710678,0,0.70710678,0\n";

// The message of the csv::ParseError the text raises (fails the test if none is raised).
std::string parse_error(const std::string& text, std::size_t expected_line) {
  try {
    parse_pouring_csv(text, "bad.csv");
  } catch (const csv::ParseError& e) {
    CHECK(e.line == expected_line);
    CHECK(e.source == "bad.csv");
    return e.what();
  }
  FAIL("no csv::ParseError for:\n" << text);
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("a well-formed CSV parses into contiguous demonstrations", "[bimanual][csv]") {
  const auto demos = parse_pouring_csv("# a comment\n" + kHeader + kRow0 + kRow1 +
                                       "\n1,3,0.0,0.6,0.3,0.1,1,0,0,0,0.6,-0.3,0.15,1,0,0,0\n");
  REQUIRE(demos.size() == 2);
  CHECK(demos[0].id == 0);
  CHECK(demos[0].location == 2);
  REQUIRE(demos[0].poses.size() == 2);
  CHECK(demos[0].time[1] == 0.1);
  CHECK(demos[0].poses[1][1] == 0.29);
  CHECK(demos[1].id == 1);
  CHECK(demos[1].location == 3);
  // The 7-digit quaternion is normalised exactly.
  CHECK(right_orientation(demos[0].poses[0]).norm() == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("a bad row fails with its line number", "[bimanual][csv]") {
  const std::string head = "# comment line 1\n" + kHeader + kRow0;  // data start on line 3
  SECTION("too few columns") {
    const std::string m = parse_error(head + "0,2,0.2,0.6,0.3\n", 4);
    CHECK(contains(m, "bad.csv:4:"));
    CHECK(contains(m, "5 fields, the header has 17"));
  }
  SECTION("too many columns") {
    parse_error(head + kRow1.substr(0, kRow1.size() - 1) + ",7\n", 4);
  }
  SECTION("a field that is not a number") {
    std::string row = kRow1;
    row.replace(row.find("0.29"), 4, "abc");
    const std::string m = parse_error(head + row, 4);
    CHECK(contains(m, "xL2"));
    CHECK(contains(m, "'abc'"));
  }
  SECTION("a number with trailing garbage, an empty field, nan") {
    for (const std::string bad : {"0.29x", "", "nan", "inf"}) {
      std::string row = kRow1;
      row.replace(row.find("0.29"), 4, bad);
      parse_error(head + row, 4);
    }
  }
  SECTION("a non-integral demo id, a negative location") {
    parse_error(head + "0.5" + kRow1.substr(1), 4);
    parse_error(head + "0,-2" + kRow1.substr(3), 4);
  }
  SECTION("a quaternion off unit norm beyond the tolerance") {
    std::string row = kRow1;
    row.replace(row.find(",1,0,0,0,"), 9, ",1.01,0,0,0,");
    const std::string m = parse_error(head + row, 4);
    CHECK(contains(m, "left quaternion"));
    CHECK(contains(m, "norm"));
    parse_error(head + "0,2,0.2,0.6,0.3,0.1,1,0,0,0,0.6,-0.3,0.15,0,0,0,0\n", 4);
  }
  SECTION("a demonstration that is not contiguous, changes location, or goes back in time") {
    const std::string other = "1,3,0.0,0.6,0.3,0.1,1,0,0,0,0.6,-0.3,0.15,1,0,0,0\n";
    CHECK(contains(parse_error(head + other + kRow1, 5), "contiguous"));
    CHECK(contains(parse_error(head + "0,4" + kRow1.substr(3), 4), "changes location"));
    CHECK(contains(parse_error(head + kRow0, 4), "does not increase"));
  }
  SECTION("a quoted field") { parse_error(head + "\"0\"" + kRow1.substr(1), 4); }
  SECTION("a wrong header, or none, or no rows") {
    CHECK(contains(parse_error("demo,location,t\n0,1,2\n", 1), "unexpected header"));
    parse_error("", 1);
    CHECK(contains(parse_error("# only\n" + kHeader, 2), "no data rows"));
  }
}

TEST_CASE("a quaternion slightly off unit norm is normalised, within the documented tolerance",
          "[bimanual][csv]") {
  const double inside = 1.0 + 0.9 * kQuaternionNormTolerance;
  const double outside = 1.0 + 1.1 * kQuaternionNormTolerance;
  auto row = [](double w) {
    return "0,0,0.0,0.6,0.3,0.1," + std::to_string(w) +
           ",0,0,0,0.6,-0.3,0.15,1,0,0,0\n";
  };
  const auto demos = parse_pouring_csv(kHeader + row(inside));
  CHECK(left_orientation(demos[0].poses[0]) == S3::Point(1, 0, 0, 0));
  CHECK_THROWS_AS(parse_pouring_csv(kHeader + row(outside)), csv::ParseError);
}

TEST_CASE("generated demonstrations survive a CSV round trip to the written precision",
          "[bimanual][csv]") {
  PouringGeneratorOptions options;
  options.samples_per_demonstration = 20;
  const auto demos = generate_pouring_demonstrations(options);
  std::ostringstream out;
  write_pouring_csv(out, demos, {"round trip"});
  const auto back = parse_pouring_csv(out.str());
  REQUIRE(back.size() == demos.size());
  for (std::size_t d = 0; d < demos.size(); ++d) {
    CHECK(back[d].id == demos[d].id);
    CHECK(back[d].location == demos[d].location);
    REQUIRE(back[d].poses.size() == demos[d].poses.size());
    for (std::size_t k = 0; k < demos[d].poses.size(); ++k) {
      CHECK(std::abs(back[d].time[k] - demos[d].time[k]) <= 0.51e-4);
      CHECK((back[d].poses[k] - demos[d].poses[k]).cwiseAbs().maxCoeff() <= 1e-6);
    }
  }
}

TEST_CASE("the committed data set is the generator's output with the default options",
          "[bimanual][csv][asset]") {
  const std::string path = test::source_path("assets/bimanual/pouring.csv");
  CHECK(path == bundled_pouring_csv_path());
  const auto demos = read_pouring_csv(path);
  REQUIRE(demos.size() == 18);
  for (int location = 0; location < 6; ++location) {
    int count = 0;
    for (const auto& d : demos) count += d.location == location;
    CHECK(count == 3);
  }
  for (const auto& d : demos) CHECK(d.poses.size() == 100);

  // Regenerating with the defaults gives the same bytes (as `riemlab bimanual-data` writes them).
  const auto generated = generate_pouring_demonstrations();
  std::ostringstream out;
  write_pouring_csv(out, generated);
  const std::string file = json::read_text_file(path);
  const std::string data_part = file.substr(file.find("demo,location"));
  CHECK(data_part == out.str());
}
