// `riemlab bimanual-data [--out CSV] [--seed N] [--samples N] [--per-location N]`: (re)writes the
// synthetic bimanual pouring demonstrations (engine/bimanual/pouring_generator.hpp) as CSV.
// With the defaults it reproduces assets/bimanual/pouring.csv byte for byte.
#include <cstdio>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/bimanual/pouring_generator.hpp"
#include "engine/io/json.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kUsage =
    "usage: riemlab bimanual-data [--out CSV] [--seed N] [--samples N] [--per-location N]\n"
    "\n"
    "Writes synthetic bimanual pouring demonstrations (6 locations; model in docs/bimanual.md).\n"
    "\n"
    "  --out CSV          output file (default: assets/bimanual/pouring.csv)\n"
    "  --seed N           random seed (default: 20170412)\n"
    "  --samples N        samples per demonstration (default: 100)\n"
    "  --per-location N   demonstrations per location (default: 3)\n";

struct Arguments {
  std::string out_path = "assets/bimanual/pouring.csv";
  bimanual::PouringGeneratorOptions options;
  bool help = false;
};

Arguments parse(Args all) {
  Arguments o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--out") {
      o.out_path = args.value();
    } else if (a == "--seed") {
      o.options.seed = cli::parse_integer(a, args.value(), std::uint64_t{0},
                                            std::numeric_limits<std::uint64_t>::max());
    } else if (a == "--samples") {
      o.options.samples_per_demonstration = cli::parse_integer(a, args.value(), 2, 100000);
    } else if (a == "--per-location") {
      o.options.demonstrations_per_location = cli::parse_integer(a, args.value(), 1, 1000);
    } else {
      throw cli::unknown_argument(a);
    }
  }
  return o;
}

}  // namespace

void check_bimanual_data_arguments(Args args) { (void)parse(args); }

int run_bimanual_data(Args all) {
  const Arguments parsed = parse(all);
  if (parsed.help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const std::string& out_path = parsed.out_path;
  const bimanual::PouringGeneratorOptions& options = parsed.options;
  const auto demos = bimanual::generate_pouring_demonstrations(options);
  std::ostringstream csv;
  bimanual::write_pouring_csv(
      csv, demos,
      {"Synthetic bimanual pouring demonstrations (riemlab; model: docs/bimanual.md).",
       "Written by: riemlab bimanual-data --seed " + std::to_string(options.seed) +
           " --samples " + std::to_string(options.samples_per_demonstration) +
           " --per-location " + std::to_string(options.demonstrations_per_location),
       "Units: t in s, positions in m, quaternions w first (hand frame to robot base frame)."});
  json::write_file_atomically(out_path, csv.str());
  std::printf("wrote %s: %zu demonstrations x %d samples\n", out_path.c_str(), demos.size(),
              options.samples_per_demonstration);
  return 0;
}

}  // namespace riemlab::app
