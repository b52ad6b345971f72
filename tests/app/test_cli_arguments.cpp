// app/cli/arguments.hpp: options with values, integers in a range, WxH sizes. Each mistake raises
// cli::UsageError with the option and the value in its message.
#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/arguments.hpp"

using riemlab::cli::ArgumentReader;
using riemlab::cli::parse_integer;
using riemlab::cli::parse_size;
using riemlab::cli::UsageError;
using Catch::Contains;

TEST_CASE("integers: the whole text, inside the range", "[cli]") {
  CHECK(parse_integer("--n", "0", 0, 10) == 0);
  CHECK(parse_integer("--n", "10", 0, 10) == 10);
  CHECK(parse_integer("--n", "-3", -5, 5) == -3);
  CHECK(parse_integer("--seed", "18446744073709551615", std::uint64_t{0},
                      std::numeric_limits<std::uint64_t>::max()) ==
        std::numeric_limits<std::uint64_t>::max());

  for (const char* bad : {"", " 1", "1 ", "+1", "1.5", "1e3", "0x10", "two", "11", "-1",
                          "99999999999999999999"}) {
    INFO("text '" << bad << "'");
    CHECK_THROWS_AS(parse_integer("--n", bad, 0, 10), UsageError);
    CHECK_THROWS_WITH(parse_integer("--n", bad, 0, 10),
                      "--n: expected an integer in [0, 10], got '" + std::string(bad) + "'");
  }
  CHECK_THROWS_WITH(parse_integer("--seed", "18446744073709551616", std::uint64_t{0},
                                  std::numeric_limits<std::uint64_t>::max()),
                    Contains("got '18446744073709551616'"));
}

TEST_CASE("sizes: WxH with both sides in range", "[cli]") {
  const auto s = parse_size("--size", "1024x768", 32, 8192);
  CHECK(s.width == 1024);
  CHECK(s.height == 768);
  CHECK(parse_size("--size", "32X8192", 32, 8192).height == 8192);
  for (const char* bad : {"", "1024", "x768", "1024x", "1024x768x2", "10x10", "1024x9000",
                          "1024 x 768", "-64x64", "axb"}) {
    INFO("text '" << bad << "'");
    CHECK_THROWS_WITH(parse_size("--size", bad, 32, 8192),
                      "--size: expected WxH with sides in [32, 8192] (e.g. 1024x768), got '" +
                          std::string(bad) + "'");
  }
}

TEST_CASE("the reader: options, values, lists", "[cli]") {
  const std::vector<std::string_view> all = {"--out", "-1", "--only", "a", "b", "--quiet", "--x"};
  ArgumentReader args(all);
  CHECK(args.next() == "--out");
  CHECK(args.value() == "-1");  // a value may start with '-'
  CHECK(args.next() == "--only");
  std::vector<std::string_view> list;
  while (args.value_follows()) list.push_back(args.value());
  CHECK(list == std::vector<std::string_view>{"a", "b"});
  CHECK(args.next() == "--quiet");
  CHECK_FALSE(args.value_follows());
  CHECK(args.next() == "--x");
  CHECK(args.done());
  CHECK_FALSE(args.value_follows());
  CHECK_THROWS_WITH(args.value(), "--x needs a value");
}
