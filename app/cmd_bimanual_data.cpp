// `riemlab bimanual-data [--out CSV] [--seed N] [--samples N] [--per-location N]`: (re)writes the
// synthetic bimanual pouring demonstrations (engine/bimanual/pouring_generator.hpp) as CSV.
// With the defaults it reproduces assets/bimanual/pouring.csv byte for byte.
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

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

unsigned long long parse_unsigned(std::string_view flag, std::string_view text,
                                  unsigned long long max) {
  unsigned long long v = 0;
  bool ok = !text.empty() && text.size() <= 20;
  for (char c : text) {
    if (c < '0' || c > '9') { ok = false; break; }
    const unsigned digit = static_cast<unsigned>(c - '0');
    if (v > (max - digit) / 10) { ok = false; break; }
    v = v * 10 + digit;
  }
  if (!ok)
    throw Error(std::string(flag) + ": '" + std::string(text) +
                "' is not an integer in [0, " + std::to_string(max) + "]");
  return v;
}

}  // namespace

int run_bimanual_data(Args args) {
  std::string out_path = "assets/bimanual/pouring.csv";
  bimanual::PouringGeneratorOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&]() -> std::string_view {
      if (i + 1 >= args.size()) throw Error(std::string(a) + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--out") {
      out_path = value();
    } else if (a == "--seed") {
      options.seed = parse_unsigned(a, value(), std::numeric_limits<std::uint64_t>::max());
    } else if (a == "--samples") {
      options.samples_per_demonstration = static_cast<int>(parse_unsigned(a, value(), 100000));
    } else if (a == "--per-location") {
      options.demonstrations_per_location = static_cast<int>(parse_unsigned(a, value(), 1000));
    } else {
      std::fprintf(stderr, "riemlab bimanual-data: unknown argument '%.*s'\n\n%s",
                   static_cast<int>(a.size()), a.data(), kUsage);
      return 2;
    }
  }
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
