// `riemlab bimanual-data [--out CSV] [--seed N] [--samples N] [--per-location N]`: (re)writes the
// synthetic bimanual pouring demonstrations (engine/bimanual/pouring_generator.hpp) as CSV,
// by default to ./pouring.csv. With the default options it reproduces the bundled data set,
// assets/bimanual/pouring.csv, byte for byte; replacing that file takes an explicit --out.
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/bimanual/pouring_generator.hpp"
#include "engine/io/assets.hpp"
#include "engine/io/output_file.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kBimanualDataUsage =
    "usage: riemlab bimanual-data [--out CSV] [--seed N] [--samples N] [--per-location N]\n"
    "\n"
    "Writes synthetic bimanual pouring demonstrations (6 locations; model in docs/bimanual.md).\n"
    "\n"
    "  --out CSV          output file (default: pouring.csv in the working directory)\n"
    "  --seed N           random seed (default: 20170412)\n"
    "  --samples N        samples per demonstration (default: 100)\n"
    "  --per-location N   demonstrations per location (default: 3)\n"
    "\n"
    "At most 1,000,000 samples in all (6 locations x per-location x samples).\n";

// Beyond this many samples the generated table would take gigabytes (about 300 bytes a sample
// in memory and in the file); the bundled data set has 1,800.
constexpr long long kMaxTotalSamples = 1'000'000;

// Whether `path` is the bundled data set, which only an explicit --out may replace.
bool is_bundled_data(const std::string& path) {
  const auto assets = io::find_assets_dir();
  std::error_code error;
  return assets && std::filesystem::equivalent(path, *assets / "bimanual" / "pouring.csv", error);
}

struct BimanualDataArguments {
  std::string out_path = "pouring.csv";
  bool out_given = false;
  bimanual::PouringGeneratorOptions options;
  bool help = false;
};

BimanualDataArguments parse_bimanual_data_arguments(Args all) {
  BimanualDataArguments o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--out") {
      o.out_path = args.value();
      o.out_given = true;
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
  const long long total =
      6LL * o.options.demonstrations_per_location * o.options.samples_per_demonstration;
  if (total > kMaxTotalSamples)
    throw cli::UsageError("--per-location " + std::to_string(o.options.demonstrations_per_location) +
                          " with --samples " + std::to_string(o.options.samples_per_demonstration) +
                          " makes " + std::to_string(total) + " samples, more than the " +
                          std::to_string(kMaxTotalSamples) + " allowed");
  return o;
}

}  // namespace

void check_bimanual_data_arguments(Args args) { (void)parse_bimanual_data_arguments(args); }

int run_bimanual_data(Args all) {
  const BimanualDataArguments parsed = parse_bimanual_data_arguments(all);
  if (parsed.help) {
    std::fputs(kBimanualDataUsage, stdout);
    return 0;
  }
  const std::string& out_path = parsed.out_path;
  const bimanual::PouringGeneratorOptions& options = parsed.options;
  if (!parsed.out_given && is_bundled_data(out_path))
    throw Error("cannot write " + out_path + ": it is the bundled data set; to replace it, give "
                "--out " + out_path + " explicitly");
  io::check_outputs({{out_path, "--out"}});
  const auto demos = bimanual::generate_pouring_demonstrations(options);
  std::ostringstream csv;
  bimanual::write_pouring_csv(
      csv, demos,
      {"Synthetic bimanual pouring demonstrations (riemlab; model: docs/bimanual.md).",
       "Written by: riemlab bimanual-data --seed " + std::to_string(options.seed) +
           " --samples " + std::to_string(options.samples_per_demonstration) +
           " --per-location " + std::to_string(options.demonstrations_per_location),
       "Units: t in s, positions in m, quaternions w first (hand frame to robot base frame)."});
  io::write_file_atomically(out_path, csv.str());
  std::printf("wrote %s: %zu demonstrations x %d samples\n", out_path.c_str(), demos.size(),
              options.samples_per_demonstration);
  return 0;
}

}  // namespace riemlab::app
