// `riemlab crossval [--data CSV] [--out JSON] [--boxplot PNG] [--threads N]`: the bimanual cross-validation of
// Sec. IV (Fig. 7). 2 demonstrations at each of the 6 locations, all C(12, 8) = 495 splits into 8
// for training and 4 for validation; per split, a Gaussian on R3 x S3 x R3 x S3 (MLE) and the
// error (1/N) sum_i ||Log_{q_hat_i}(q_i)|| of P(q_R | x_R, q_L, x_L) over the validation samples.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figure_renderer.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/crossval.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/io/assets.hpp"
#include "engine/io/json.hpp"
#include "engine/io/output_file.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kCrossvalUsage =
    "usage: riemlab crossval [--data CSV] [--out JSON] [--boxplot PNG] [--threads N]\n"
    "\n"
    "Cross-validation of the bimanual pouring model (Sec. IV, Fig. 7): 2 demonstrations at each\n"
    "of the 6 locations, every split of these 12 into 8 for training and 4 for validation\n"
    "(495 splits). Prints the median, the quartiles and the outlying splits.\n"
    "\n"
    "  --data CSV    demonstrations (default: bimanual/pouring.csv in riemlab's assets); format\n"
    "                in docs/bimanual.md: demo,location,t,xL1..3,qLw,qLx,qLy,qLz,xR1..3,qRw..qRz\n"
    "  --out JSON    also write every split's error and the box statistics as JSON\n"
    "  --boxplot PNG also draw the boxplot of the errors (Fig. 7, 1024x1024)\n"
    "  --threads N   worker threads (default: the number of cores)\n";

std::string join_ids(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) {  // (appending in two steps: GCC 12 warns -Wrestrict on "," + to_string)
    if (!s.empty()) s += ',';
    s += std::to_string(id);
  }
  return s;
}

// Fig. 7 of these results (the figure's scene file gives its name and description), as a PNG.
void write_boxplot(const std::string& path, const bimanual::CrossvalResult& result,
                   const std::string& data_path, const json::Value& config) {
  const figures::Figure figure = figures::boxplot_figure(config, result, data_path);
  figures::FigureRenderer renderer;
  render::write_png(path, renderer.draw(figure, 1024, 1024));
  std::printf("wrote %s\n", path.c_str());
}

struct CrossvalArguments {
  std::string data_path, out_path, boxplot_path;
  bimanual::CrossvalOptions options;
  bool help = false;
};

CrossvalArguments parse_crossval_arguments(Args all) {
  CrossvalArguments o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--data") {
      o.data_path = args.value();
    } else if (a == "--out") {
      o.out_path = args.value();
    } else if (a == "--boxplot") {
      o.boxplot_path = args.value();
    } else if (a == "--threads") {
      o.options.threads = cli::parse_integer(a, args.value(), 1, 256);
    } else {
      throw cli::unknown_argument(a);
    }
  }
  return o;
}

// The cross-validation's summary on standard output: the design, the box, every outlying split,
// the splits whose validation locations are absent from training.
void print_report(const bimanual::CrossvalResult& result) {
  const auto& design = result.design;
  const std::size_t n = result.demonstration_ids.size();
  std::printf("design: %d demonstrations per location (%zu: ids %s), %d for training, %zu for "
              "validation\n",
              design.demonstrations_per_location, n, join_ids(result.demonstration_ids).c_str(),
              design.training_size, n - static_cast<std::size_t>(design.training_size));
  std::printf("splits: %zu\n", result.splits.size());
  std::printf("error: mean over the validation samples of ||Log_{q_hat}(q_R)|| (rad, S3 tangent "
              "norm = half the rotation angle)\n");
  const auto& box = result.box;
  std::printf("  median %.4f   quartiles %.4f .. %.4f (IQR %.4f)   whiskers %.4f .. %.4f   "
              "range %.4f .. %.4f\n",
              box.median, box.lower_quartile, box.upper_quartile, box.interquartile_range(),
              box.lower_whisker, box.upper_whisker, box.minimum, box.maximum);

  std::size_t far = 0;
  for (const auto& o : box.outliers) far += o.far;
  std::printf("outlying splits (beyond %.1f IQR; far: beyond %.1f IQR): %zu (far: %zu)\n",
              bimanual::kWhiskerReach, bimanual::kFarOutlierReach, box.outliers.size(), far);
  for (auto it = box.outliers.rbegin(); it != box.outliers.rend(); ++it) {
    const bimanual::SplitResult& s = result.splits[it->index];
    std::printf("  split %3zu  error %.4f%s  validation ids %s%s\n", it->index, it->value,
                it->far ? " (far)" : "      ", join_ids(s.validation_ids).c_str(),
                s.disjoint_locations ? "  [validation locations not in training]" : "");
  }
  std::vector<double> disjoint, shared;
  for (const auto& s : result.splits) (s.disjoint_locations ? disjoint : shared).push_back(s.error);
  if (!disjoint.empty()) {
    const auto d = bimanual::box_statistics(disjoint);
    const auto o = bimanual::box_statistics(shared);
    std::printf("splits whose validation locations are all absent from training: %zu, median "
                "error %.4f (range %.4f .. %.4f); the other %zu: median %.4f\n",
                disjoint.size(), d.median, d.minimum, d.maximum, shared.size(), o.median);
  }
}

}  // namespace

void check_crossval_arguments(Args args) { (void)parse_crossval_arguments(args); }

int run_crossval(Args all) {
  CrossvalArguments parsed = parse_crossval_arguments(all);
  if (parsed.help) {
    std::fputs(kCrossvalUsage, stdout);
    std::printf("\n%s", io::describe_asset_search().c_str());
    return 0;
  }
  std::string& data_path = parsed.data_path;
  const std::string& out_path = parsed.out_path;
  const std::string& boxplot_path = parsed.boxplot_path;
  const bimanual::CrossvalOptions& options = parsed.options;
  if (data_path.empty()) data_path = bimanual::bundled_pouring_csv_path();
  // Every output checked, and Fig. 7's configuration read, before the 495 fits.
  std::vector<io::NamedFile> outputs, inputs = {{data_path, "the demonstrations (--data)"}};
  if (!out_path.empty()) outputs.push_back({out_path, "--out"});
  json::Value boxplot_config;
  if (!boxplot_path.empty()) {
    outputs.push_back({boxplot_path, "--boxplot"});
    const std::filesystem::path figure_dir = figures::default_figure_dir();
    inputs.push_back({(figure_dir / "fig7.json").string(), "the configuration of fig7"});
    boxplot_config = figures::load_figure_config(figure_dir, "fig7");
  }
  io::check_outputs(outputs, inputs);

  const std::vector<bimanual::Demonstration> demos = bimanual::read_pouring_csv(data_path);
  std::size_t samples = 0;
  std::set<int> locations;
  for (const auto& d : demos) {
    samples += d.poses.size();
    locations.insert(d.location);
  }
  std::printf("data: %s: %zu demonstrations at %zu locations, %zu samples\n", data_path.c_str(),
              demos.size(), locations.size(), samples);

  const auto start = std::chrono::steady_clock::now();
  const bimanual::CrossvalResult result = bimanual::run_crossval(demos, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  print_report(result);
  std::printf("time: %.3f s for %zu splits on %d thread(s)\n", seconds, result.splits.size(),
              result.threads);

  if (!out_path.empty()) {
    json::Value doc = bimanual::to_json(result);
    doc.set("data", data_path);
    doc.set("seconds", seconds);
    json::write_file_atomically(out_path, json::dump(doc) + "\n");
    std::printf("wrote %s\n", out_path.c_str());
  }
  if (!boxplot_path.empty()) write_boxplot(boxplot_path, result, data_path, boxplot_config);
  return 0;
}

}  // namespace riemlab::app
