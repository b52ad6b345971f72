// Every `riemlab` subcommand, run as a separate process on a command-line mistake: exit code 2,
// and on stderr the subcommand, the option, the value and where the options are listed. A mistake
// is caught before anything runs (no display, no OpenGL, no file written).
#include <catch2/catch.hpp>

#include <string>

#include "tests/support/process.hpp"

namespace {

using riemlab::test::ProcessRun;

ProcessRun run_riemlab(const std::string& arguments) {
  // Appended, not `std::string(RIEMLAB_BINARY) + " " + arguments`: GCC 12 at -O1 warns on that
  // temporary's inlined copy (a false -Warray-bounds).
  std::string command = RIEMLAB_BINARY;
  command += ' ';
  command += arguments;
  return riemlab::test::run_process(command);
}

void check_usage_error(const std::string& arguments, const std::string& message) {
  INFO("riemlab " << arguments);
  const ProcessRun r = run_riemlab(arguments);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(message) != std::string::npos);
  const std::string command = arguments.substr(0, arguments.find(' '));
  CHECK(r.err.find("riemlab " + command + ": ") == 0);
  CHECK(r.err.find("riemlab " + command + " --help lists the options") != std::string::npos);
}

}  // namespace

TEST_CASE("each subcommand: a bad number, a bad size, a missing value, an unknown option",
          "[cli]") {
  check_usage_error("crossval --threads 0", "--threads: expected an integer in [1, 256], got '0'");
  check_usage_error("crossval --threads two", "got 'two'");
  check_usage_error("crossval --data", "--data needs a value");
  check_usage_error("crossval --fast", "unknown argument '--fast'");

  check_usage_error("bimanual-data --seed -1", "--seed: expected an integer in [0, 18446744073709551615], got '-1'");
  check_usage_error("bimanual-data --samples 1", "--samples: expected an integer in [2, 100000], got '1'");
  check_usage_error("bimanual-data --per-location 3.5", "got '3.5'");

  check_usage_error("render x.json -o x.png --size 0x10", "--size: expected WxH with sides in [1, 8192]");
  check_usage_error("render x.json -o x.png --bench many", "--bench: expected an integer in [0, 100000], got 'many'");
  check_usage_error("render x.json", "no output given (-o OUT.png)");
  check_usage_error("render -o x.png", "no scene file given");
  check_usage_error("render a.json b.json -o x.png", "more than one scene file given ('a.json', 'b.json')");

  check_usage_error("figures --size 1024", "--size: expected WxH with sides in [32, 8192] (e.g. 1024x768), got '1024'");
  check_usage_error("figures --only", "--only needs at least one figure name");
  check_usage_error("figures --only fig99", "unknown figure 'fig99' (known: fig1a, ");

  check_usage_error("gui --size 1280", "--size: expected WxH with sides in [64, 8192]");
  check_usage_error("gui --frames -5", "--frames: expected an integer in [1, 10000000], got '-5'");
  check_usage_error("gui --scene", "--scene needs a value");

  check_usage_error("manifold", "needs a manifold NAME");
  check_usage_error("manifold R1xQ3", "unknown factor 'Q3'");
  check_usage_error("manifold R0", "R^n needs 1 <= n <= 1024");
  check_usage_error("manifold R1 S2", "unknown argument 'S2'");
}

TEST_CASE("riemlab manifold describes a user's product: factors, offsets, origin", "[cli]") {
  const ProcessRun r = run_riemlab("manifold R1xR3xS3");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("R1 x R3 x S3: dimension 7, a point has 8 coordinates") == 0);
  CHECK(r.out.find("factor 2  S3    point [4, 8)  tangent [4, 7)") != std::string::npos);
  CHECK(r.out.find("origin e = (0, 0, 0, 0, 1, 0, 0, 0)") != std::string::npos);
  const ProcessRun j = run_riemlab("manifold 'r1 * s2' --json");
  CHECK(j.exit_code == 0);
  CHECK(j.out.find("\"manifold\": \"R1xS2\"") != std::string::npos);
  CHECK(j.out.find("\"ambient_dim\": 4") != std::string::npos);
}

TEST_CASE("help is not a mistake, an unknown subcommand is", "[cli]") {
  for (const char* command : {"crossval", "bimanual-data", "render", "figures", "gui", "manifold"}) {
    INFO(command);
    const ProcessRun r = run_riemlab(std::string(command) + " --help");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("usage: riemlab " + std::string(command)) == 0);
    CHECK(r.err.empty());
  }
  const ProcessRun r = run_riemlab("frobnicate");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("unknown command 'frobnicate'") != std::string::npos);
}
