// `riemlab demo-data [--out CSV] [--frames JSON] [--seed N] [--demos N] [--samples N]`: writes the
// synthetic reach demonstrations on R1xR3xS3 (engine/learn/reach_generator.hpp) and their start
// and end frames. With the defaults it reproduces the bundled assets/demos/reach.csv and
// reach_frames.json byte for byte; replacing those takes an explicit --out and --frames.
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/errors.hpp"
#include "engine/io/assets.hpp"
#include "engine/io/output_file.hpp"
#include "engine/learn/frames_file.hpp"
#include "engine/learn/reach_generator.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kDemoDataUsage =
    "usage: riemlab demo-data [--out CSV] [--frames JSON] [--seed N] [--demos N] [--samples N]\n"
    "\n"
    "Writes synthetic demonstrations of a reach on R1xR3xS3 (time, position, orientation) from a\n"
    "start pose to an end pose that differ per demonstration, and their start and end frames.\n"
    "\n"
    "  --out CSV      the demonstrations (default: reach.csv in the working directory)\n"
    "  --frames JSON  their frames (default: reach_frames.json beside --out)\n"
    "  --seed N       random seed (default: 20261221)\n"
    "  --demos N      demonstrations, 1 to 1000 (default: 6)\n"
    "  --samples N    samples per demonstration, 2 to 10000 (default: 100)\n";

// Whether `path` is one of the bundled files, which only an explicit --out / --frames may replace.
bool is_bundled(const std::string& path, const char* name) {
  const auto assets = io::find_assets_dir();
  std::error_code error;
  return assets && std::filesystem::equivalent(path, *assets / "demos" / name, error);
}

struct DemoDataArguments {
  std::string out = "reach.csv";
  bool out_given = false;
  std::string frames;
  bool frames_given = false;
  learn::ReachOptions options;
  bool help = false;
};

DemoDataArguments parse_demo_data_arguments(Args all) {
  DemoDataArguments o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--out") {
      o.out = std::string(args.value());
      o.out_given = true;
    } else if (a == "--frames") {
      o.frames = std::string(args.value());
      o.frames_given = true;
    } else if (a == "--seed") {
      o.options.seed = cli::parse_integer(a, args.value(), std::uint64_t{0},
                                            std::numeric_limits<std::uint64_t>::max());
    } else if (a == "--demos") {
      o.options.demonstrations = cli::parse_integer(a, args.value(), 1, 1000);
    } else if (a == "--samples") {
      o.options.samples = cli::parse_integer(a, args.value(), 2, 10000);
    } else {
      throw cli::unknown_argument(a);
    }
  }
  if (o.frames.empty()) {
    const std::string stem = o.out.ends_with(".csv") ? o.out.substr(0, o.out.size() - 4) : o.out;
    o.frames = stem + "_frames.json";
  }
  return o;
}

}  // namespace

void check_demo_data_arguments(Args args) { (void)parse_demo_data_arguments(args); }

int run_demo_data(Args all) {
  const DemoDataArguments o = parse_demo_data_arguments(all);
  if (o.help) {
    std::fputs(kDemoDataUsage, stdout);
    return 0;
  }
  if ((!o.out_given && is_bundled(o.out, "reach.csv")) ||
      (!o.frames_given && is_bundled(o.frames, "reach_frames.json")))
    throw Error("cannot write " + o.out + " and " + o.frames + ": they are the bundled data set; to "
                "replace them, give --out and --frames explicitly");
  io::check_outputs({{o.out, "--out"}, {o.frames, "--frames"}});
  const learn::Reach reach = learn::make_reach(o.options);
  std::ostringstream csv;
  learn::write_demonstrations_csv(
      csv, reach.demos,
      {"Synthetic reach demonstrations (riemlab demo-data --seed " +
           std::to_string(o.options.seed) + " --demos " +
           std::to_string(o.options.demonstrations) + " --samples " +
           std::to_string(o.options.samples) + "; engine/learn/reach_generator.hpp).",
       "t in [0, 1]; position x, y, z in m; orientation qw, qx, qy, qz (w first). " +
           std::to_string(reach.flipped) + " samples are written as -q (the same rotation)."});
  io::write_file_atomically(o.out, csv.str());
  io::write_file_atomically(o.frames,
                            json::dump(learn::demonstration_frames_json(reach.demos, reach.frames)) +
                                "\n");
  std::printf("wrote %s (%d demonstrations x %d samples) and %s\n", o.out.c_str(),
              o.options.demonstrations, o.options.samples, o.frames.c_str());
  return 0;
}

}  // namespace riemlab::app
