// `riemlab fit DEMOS.csv --manifold M --components K|KMIN:KMAX ... -o MODEL.json`: a GMM (or, with
// --frames, a TP-GMM) fitted to a user's demonstrations by EM, K chosen by BIC, written as a model
// file (docs/model-format.md). EM's progress goes to standard error, the report to standard
// output; --hold-out leaves demonstrations out of the fit and reports how well the model
// reproduces them.
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/errors.hpp"
#include "engine/io/output_file.hpp"
#include "engine/learn/fit.hpp"
#include "engine/learn/frames_file.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/learn/reproduce.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kFitUsage =
    "usage: riemlab fit DEMOS.csv [--manifold M] --components K|KMIN:KMAX -o MODEL.json\n"
    "                   [--init time|kmeans++] [--seed S] [--regularization R]\n"
    "                   [--frames FRAMES.json] [--hold-out DEMO,...] [--max-steps N] [--quiet]\n"
    "\n"
    "Fits a GMM on the manifold M (R1xR3xS3: time, position, orientation) to the demonstrations\n"
    "(format: docs/data-format.md) by EM, and writes it as a model file (docs/model-format.md).\n"
    "\n"
    "  --manifold M         the manifold (default: the file's '# manifold:' line)\n"
    "  --components K       components; KMIN:KMAX fits each K and keeps the lowest BIC\n"
    "  --init time          K equal bins of factor 0, which must be R1 (the default)\n"
    "  --init kmeans++      k-means++ from --seed, then Lloyd iterations\n"
    "  --seed S             k-means++'s seed, 0 to 2^53 (default 1)\n"
    "  --regularization R   shrinkage:L (default shrinkage:0.001), min-eigenvalue:L, or none\n"
    "  --frames FILE        a TP-GMM: one GMM per frame of FILE's task parameters (A, b)\n"
    "  --hold-out D,...     leave these demonstrations out; report their reproduction error\n"
    "  --max-steps N        EM's step cap (default 100, at most 100000)\n"
    "  --quiet              no progress on standard error\n"
    "  -o, --out MODEL      the model file to write\n";

struct FitArguments {
  std::string data;
  std::optional<std::string> manifold;
  std::optional<std::string> frames;
  std::string out;
  learn::FitOptions fit;
  std::string init = "time";
  std::vector<std::string> hold_out;
  bool components_given = false;
  bool quiet = false;
  bool help = false;
};

Regularization parse_regularization(std::string_view option, std::string_view text) {
  if (text == "none") return Regularization::none();
  const std::size_t colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  if (colon == std::string_view::npos || (kind != "shrinkage" && kind != "min-eigenvalue"))
    throw cli::UsageError(std::string(option) + ": expected shrinkage:L, min-eigenvalue:L or "
                          "none, got '" + std::string(text) + "'");
  const double lambda = cli::parse_number(option, text.substr(colon + 1), 0.0, 1.0);
  return kind == "shrinkage" ? Regularization::shrinkage(lambda)
                             : Regularization::min_eigenvalue(lambda);
}

void parse_components(std::string_view option, std::string_view text, learn::FitOptions& fit) {
  const std::size_t colon = text.find(':');
  fit.k_min = cli::parse_integer(option, text.substr(0, colon), 1, learn::kMaxComponents);
  fit.k_max = colon == std::string_view::npos
                  ? fit.k_min
                  : cli::parse_integer(option, text.substr(colon + 1), fit.k_min,
                                       learn::kMaxComponents);
  if (fit.k_max - fit.k_min >= 100)
    throw cli::UsageError(std::string(option) + ": at most 100 values of K at once, got '" +
                          std::string(text) + "'");
}

std::vector<std::string> split_list(std::string_view text) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    if (end > start) out.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

FitArguments parse_fit_arguments(Args all) {
  FitArguments o;
  o.fit.em.regularization = Regularization::shrinkage(1e-3);
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--manifold") {
      o.manifold = std::string(args.value());
      try {
        (void)Manifold::parse(*o.manifold);
      } catch (const DimensionError& e) {
        throw cli::UsageError("--manifold: " + std::string(e.what()));
      }
    } else if (a == "--components") {
      parse_components(a, args.value(), o.fit);
      o.components_given = true;
    } else if (a == "--init") {
      const std::string_view v = args.value();
      if (v != "time" && v != "kmeans++")
        throw cli::UsageError("--init: expected time or kmeans++, got '" + std::string(v) + "'");
      o.init = std::string(v);
      o.fit.init = v == "time" ? learn::Init::Time : learn::Init::KMeans;
    } else if (a == "--seed") {
      o.fit.seed = cli::parse_integer(a, args.value(), std::uint64_t{0}, std::uint64_t{1} << 53);
    } else if (a == "--regularization") {
      o.fit.em.regularization = parse_regularization(a, args.value());
    } else if (a == "--frames") {
      o.frames = std::string(args.value());
    } else if (a == "--hold-out") {
      o.hold_out = split_list(args.value());
      if (o.hold_out.empty()) throw cli::UsageError("--hold-out needs demonstration labels");
    } else if (a == "--max-steps") {
      o.fit.em.max_steps = cli::parse_integer(a, args.value(), 1, 100000);
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "-o" || a == "--out") {
      o.out = std::string(args.value());
    } else if (!a.starts_with("-") && o.data.empty()) {
      o.data = std::string(a);
    } else {
      throw cli::unknown_argument(a);
    }
  }
  if (o.data.empty()) throw cli::UsageError("no demonstrations file given (DEMOS.csv)");
  if (!o.components_given) throw cli::UsageError("no --components given (K or KMIN:KMAX)");
  if (o.out.empty()) throw cli::UsageError("no output given (-o MODEL.json)");
  return o;
}

// The held-out demonstrations' indices; the others are fitted. Throws for an unknown label.
std::vector<std::size_t> held_out(const learn::DemonstrationSet& demos,
                                  const std::vector<std::string>& labels) {
  std::vector<std::size_t> out;
  for (const std::string& label : labels) {
    std::size_t d = 0;
    while (d < demos.demos.size() && demos.demos[d].label != label) ++d;
    if (d == demos.demos.size())
      throw DataError("--hold-out: there is no demonstration '" + label + "' in " + demos.source);
    out.push_back(d);
  }
  if (out.size() >= demos.demos.size())
    throw DataError("--hold-out: every demonstration is held out; none is left to fit");
  return out;
}

learn::DemonstrationSet subset(const learn::DemonstrationSet& all, const std::vector<std::size_t>& out,
                               bool keep_out) {
  learn::DemonstrationSet s = all;
  s.demos.clear();
  for (std::size_t d = 0; d < all.demos.size(); ++d) {
    const bool is_out = std::find(out.begin(), out.end(), d) != out.end();
    if (is_out == keep_out) s.demos.push_back(all.demos[d]);
  }
  return s;
}

learn::DemonstrationFrames frames_of(const learn::DemonstrationFrames& all,
                                     const learn::DemonstrationSet& everything,
                                     const learn::DemonstrationSet& part) {
  learn::DemonstrationFrames out;
  for (const learn::Demonstration& d : part.demos)
    for (std::size_t i = 0; i < everything.demos.size(); ++i)
      if (everything.demos[i].label == d.label) out.push_back(all[i]);
  return out;
}

void print_scores(const std::vector<learn::FitResult>& fits) {
  for (std::size_t j = 0; j < fits.size(); ++j) {
    if (fits.size() > 1) std::printf("frame %zu:\n", j);
    for (const learn::KScore& s : fits[j].scores)
      std::printf("  K = %-3d average log-likelihood %12.6f  BIC %14.3f  %s%s\n", s.k,
                  s.average_log_likelihood, s.bic, s.report.to_string().c_str(),
                  static_cast<std::size_t>(s.k) == fits[j].gmm.size() ? "  <- kept" : "");
  }
}

// Reproduces each held-out demonstration at its own times (GMR on factor 0, and for a TP-GMM its
// own frames) and prints the error per output factor.
void report_held_out(const learn::Model& model, const learn::DemonstrationSet& out,
                     const learn::DemonstrationFrames& frames, int time_factor) {
  const int inputs[] = {time_factor};
  std::printf("held out:\n");
  for (std::size_t d = 0; d < out.demos.size(); ++d) {
    const learn::Demonstration& demo = out.demos[d];
    const FactorSplit split(model.manifold(), inputs);
    const Eigen::MatrixXd at = demo.points(split.input_point(), Eigen::indexing::all);
    const learn::Reproduction r = learn::reproduce(
        model, inputs, at, model.task_parameterized ? frames.at(d) : std::vector<TaskParameters<Manifold>>{});
    std::printf("  %s (%lld samples):", demo.label.c_str(), static_cast<long long>(at.cols()));
    for (const learn::FactorError& e :
         learn::reproduction_error(r, demo.points(split.output_point(), Eigen::indexing::all)))
      std::printf("  %s rms %.4g max %.4g", e.factor.c_str(), e.rms, e.max);
    std::printf("\n");
  }
}

std::string command_line(Args all) {
  std::string c = "riemlab fit";
  for (std::string_view a : all) {
    c += ' ';
    c += a;
  }
  return c;
}

}  // namespace

void check_fit_arguments(Args args) { (void)parse_fit_arguments(args); }

int run_fit(Args all) {
  const FitArguments o = parse_fit_arguments(all);
  if (o.help) {
    std::fputs(kFitUsage, stdout);
    return 0;
  }
  std::vector<io::NamedFile> inputs{{o.data, "the demonstrations"}};
  if (o.frames) inputs.push_back({*o.frames, "--frames"});
  io::check_outputs({{o.out, "-o"}}, inputs);

  std::optional<Manifold> manifold;
  if (o.manifold) manifold = Manifold::parse(*o.manifold);
  const learn::DemonstrationSet all_demos = learn::read_demonstrations_csv(o.data, manifold);
  const std::vector<std::size_t> out = held_out(all_demos, o.hold_out);
  const learn::DemonstrationSet demos = subset(all_demos, out, false);
  learn::DemonstrationFrames all_frames;
  if (o.frames) all_frames = learn::read_demonstration_frames(*o.frames, all_demos);
  std::printf("%s: %zu demonstrations, %lld samples on %s (%d quaternion sign flips made "
              "continuous, %d sphere points normalised)\n",
              o.data.c_str(), all_demos.demos.size(),
              static_cast<long long>(all_demos.samples()), all_demos.manifold.key().c_str(),
              all_demos.sign_flips, all_demos.normalised);

  learn::FitProgress progress;
  if (!o.quiet)
    progress = [](int k, int step, double l) {
      std::fprintf(stderr, "K = %d, EM step %d: average log-likelihood %.6f\n", k, step, l);
    };
  std::vector<learn::FitResult> fits;
  if (o.frames) {
    fits = learn::fit_tpgmm(demos, frames_of(all_frames, all_demos, demos), o.fit, progress);
  } else {
    fits.push_back(learn::fit_gmm(demos.manifold, demos.all_points(), o.fit, progress));
  }
  print_scores(fits);

  learn::Model model{{}, o.frames.has_value(), {}};
  for (const learn::FitResult& f : fits) {
    model.frames.push_back(f.gmm);
    if (o.frames) model.info.frame_em.push_back(f.report);
  }
  learn::ModelInfo& info = model.info;
  info.em = fits.front().report;
  info.init = o.init;
  info.seed = o.fit.seed;
  info.regularization = o.fit.em.regularization;
  for (const learn::KScore& s : fits.front().scores) info.bic.emplace_back(s.k, s.bic);
  info.data_file = o.data;
  info.demonstrations = static_cast<int>(demos.demos.size());
  info.samples = demos.samples();
  info.sign_flips = all_demos.sign_flips;
  info.command = command_line(all);
  if (!out.empty()) {
    const learn::DemonstrationSet held = subset(all_demos, out, true);
    report_held_out(model, held, o.frames ? frames_of(all_frames, all_demos, held)
                                          : learn::DemonstrationFrames{},
                    o.fit.time_factor);
  }
  learn::write_model(o.out, model);
  std::printf("wrote %s: %s with K = %zu on %s\n", o.out.c_str(),
              o.frames ? "a TP-GMM" : "a GMM", model.gmm().size(), model.manifold().key().c_str());
  return 0;
}

}  // namespace riemlab::app
