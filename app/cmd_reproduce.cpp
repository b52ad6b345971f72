// `riemlab reproduce MODEL.json --inputs FACTORS --at VALUES|--at-csv FILE -o OUT.csv|OUT.json`:
// GMR (eqs. 19-25) of a fitted model at each input, or for a task-parameterized model
// (--frames NEW.json) the product of its frames' GMRs in the new situation (Sec. III-D); the
// means (ambient coordinates) and covariances (tangent, row-major) as CSV or JSON by the output's
// extension.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/errors.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/input_file.hpp"
#include "engine/io/output_file.hpp"
#include "engine/learn/frames_file.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/learn/reproduce.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kReproduceUsage =
    "usage: riemlab reproduce MODEL.json [--inputs F,...] (--at VALUES | --at-csv FILE)\n"
    "                         [--frames NEW.json] -o OUT.csv|OUT.json\n"
    "\n"
    "GMR of the model at each input: the output's mean and covariance (eqs. 19-25). For a\n"
    "task-parameterized model, the product of its frames' GMRs moved to the new situation.\n"
    "\n"
    "  --inputs F,...    the model's factors given as input, in increasing order (default 0)\n"
    "  --at VALUES       input points, comma-separated (each input point's coordinates in turn),\n"
    "                    or START:STOP:COUNT for COUNT evenly spaced values of a 1-D input\n"
    "  --at-csv FILE     input points, one per row of a CSV with a header (at most 1,000,000)\n"
    "  --frames NEW.json the new situation's frames (a TP-GMM model; docs/data-format.md)\n"
    "  --track           also a controller's trajectory tracking the reproduction (batch LQR,\n"
    "                    docs/control.md): track_*, vel_*, ctl_* columns, or \"track\" in JSON\n"
    "  --dt S            the controller's time step (default: the inputs' spacing when the input\n"
    "                    is 1-D and evenly spaced, else 0.01)\n"
    "  --control-cost R  the weight r of the controls, R = r I (default 0.001)\n"
    "  --horizon H       a receding horizon of H steps (model predictive control; default: all)\n"
    "  --start VALUES    where the controller starts, a point of the output (default: the first\n"
    "                    mean)\n"
    "  -o, --out OUT     OUT.csv (a header, then in_*, mean_*, cov_i_j per row) or OUT.json\n";

constexpr long long kMaxInputs = 1'000'000;

struct ReproduceArguments {
  std::string model;
  std::vector<int> inputs{0};
  std::optional<std::string> at;
  std::optional<std::string> at_csv;
  std::optional<std::string> frames;
  std::string out;
  bool track = false;
  std::optional<double> dt;
  double control_cost = 1e-3;
  int horizon = 0;
  std::optional<std::string> start;
  bool help = false;
};

std::vector<std::string_view> split(std::string_view text, char by) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(by, start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

ReproduceArguments parse_reproduce_arguments(Args all) {
  ReproduceArguments o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--inputs") {
      o.inputs.clear();
      for (std::string_view f : split(args.value(), ','))
        o.inputs.push_back(cli::parse_integer(a, f, 0, kMaxFactors - 1));
    } else if (a == "--at") {
      o.at = std::string(args.value());
    } else if (a == "--at-csv") {
      o.at_csv = std::string(args.value());
    } else if (a == "--frames") {
      o.frames = std::string(args.value());
    } else if (a == "--track") {
      o.track = true;
    } else if (a == "--dt") {
      o.dt = cli::parse_number(a, args.value(), 1e-9, 1e3);
    } else if (a == "--control-cost") {
      o.control_cost = cli::parse_number(a, args.value(), 1e-12, 1e12);
    } else if (a == "--horizon") {
      o.horizon = cli::parse_integer(a, args.value(), 2, 100000);
    } else if (a == "--start") {
      o.start = std::string(args.value());
      for (std::string_view v : split(*o.start, ',')) cli::parse_number("--start", v, -1e300, 1e300);
    } else if (a == "-o" || a == "--out") {
      o.out = std::string(args.value());
    } else if (!a.starts_with("-") && o.model.empty()) {
      o.model = std::string(a);
    } else {
      throw cli::unknown_argument(a);
    }
  }
  if (o.model.empty()) throw cli::UsageError("no model file given (MODEL.json)");
  if (o.at.has_value() == o.at_csv.has_value())
    throw cli::UsageError("give the inputs with one of --at VALUES and --at-csv FILE");
  if (o.out.empty()) throw cli::UsageError("no output given (-o OUT.csv or OUT.json)");
  if (!o.out.ends_with(".csv") && !o.out.ends_with(".json"))
    throw cli::UsageError("-o: the output must end in .csv or .json, got '" + o.out + "'");
  if (!o.track && (o.dt || o.horizon || o.start))
    throw cli::UsageError("--dt, --horizon and --start are options of --track");
  if (o.at) {  // the numbers are checked here, before anything is read
    const std::vector<std::string_view> range = split(*o.at, ':');
    if (range.size() == 3) {
      cli::parse_number("--at", range[0], -1e300, 1e300);
      cli::parse_number("--at", range[1], -1e300, 1e300);
      cli::parse_integer("--at", range[2], 1LL, kMaxInputs);
    } else {
      const std::vector<std::string_view> values = split(*o.at, ',');
      if (static_cast<long long>(values.size()) > kMaxInputs)
        throw cli::UsageError("--at: more than " + std::to_string(kMaxInputs) + " values");
      for (std::string_view v : values) cli::parse_number("--at", v, -1e300, 1e300);
    }
  }
  return o;
}

// The input points of --at, `width` coordinates each.
Eigen::MatrixXd inputs_of(const std::string& at, int width) {
  const std::vector<std::string_view> range = split(at, ':');
  if (range.size() == 3) {
    if (width != 1)
      throw cli::UsageError("--at: START:STOP:COUNT is for a 1-D input; this one has " +
                            std::to_string(width) + " coordinates");
    const double start = cli::parse_number("--at", range[0], -1e300, 1e300);
    const double stop = cli::parse_number("--at", range[1], -1e300, 1e300);
    const long long n = cli::parse_integer("--at", range[2], 1LL, kMaxInputs);
    Eigen::MatrixXd x(1, n);
    for (long long i = 0; i < n; ++i) x(0, i) = n == 1 ? start : start + (stop - start) * i / (n - 1);
    return x;
  }
  const std::vector<std::string_view> values = split(at, ',');
  if (values.size() % width != 0)
    throw cli::UsageError("--at: " + std::to_string(values.size()) + " numbers for input points of " +
                          std::to_string(width) + " coordinates each");
  Eigen::MatrixXd x(width, static_cast<Eigen::Index>(values.size() / width));
  for (std::size_t i = 0; i < values.size(); ++i)
    x(static_cast<Eigen::Index>(i % width), static_cast<Eigen::Index>(i / width)) =
        cli::parse_number("--at", values[i], -1e300, 1e300);
  return x;
}

Eigen::MatrixXd inputs_of_csv(const std::string& path, int width) {
  const csv::Table table = csv::read_file(path);
  if (static_cast<int>(table.header.size()) != width)
    throw csv::ParseError(path, table.header_line,
                          "expected " + std::to_string(width) + " columns (the input point's "
                          "coordinates), found " + std::to_string(table.header.size()));
  if (table.rows.empty()) throw csv::ParseError(path, table.header_line, "no input points");
  if (static_cast<long long>(table.rows.size()) > kMaxInputs)
    throw csv::ParseError(path, table.rows[kMaxInputs].line,
                          "more than " + std::to_string(kMaxInputs) + " input points");
  Eigen::MatrixXd x(width, static_cast<Eigen::Index>(table.rows.size()));
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    for (int c = 0; c < width; ++c) x(c, static_cast<Eigen::Index>(r)) = table.number(table.rows[r], c);
  return x;
}

// The controller's time step: --dt, or the inputs' spacing when they are 1-D and evenly spaced.
double time_step(const ReproduceArguments& o, const Eigen::MatrixXd& at) {
  if (o.dt) return *o.dt;
  if (at.rows() == 1 && at.cols() >= 2) {
    const double step = at(0, 1) - at(0, 0);
    bool even = step > 0.0;
    for (Eigen::Index s = 1; even && s < at.cols(); ++s)
      even = std::abs(at(0, s) - at(0, s - 1) - step) <= 1e-9 * std::max(1.0, std::abs(step));
    if (even) return step;
  }
  return 0.01;
}

Eigen::VectorXd start_of(const std::string& text, const Manifold& output) {
  const std::vector<std::string_view> values = split(text, ',');
  if (static_cast<int>(values.size()) != output.ambient_dim())
    throw cli::UsageError("--start: a point of " + output.key() + " has " +
                          std::to_string(output.ambient_dim()) + " coordinates, got " +
                          std::to_string(values.size()));
  Eigen::VectorXd x(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    x[i] = cli::parse_number("--start", values[i], -1e300, 1e300);
  return x;
}

}  // namespace

void check_reproduce_arguments(Args args) { (void)parse_reproduce_arguments(args); }

int run_reproduce(Args all) {
  const ReproduceArguments o = parse_reproduce_arguments(all);
  if (o.help) {
    std::fputs(kReproduceUsage, stdout);
    return 0;
  }
  std::vector<io::NamedFile> inputs{{o.model, "the model"}};
  if (o.at_csv) inputs.push_back({*o.at_csv, "--at-csv"});
  if (o.frames) inputs.push_back({*o.frames, "--frames"});
  io::check_outputs({{o.out, "-o"}}, inputs);

  const learn::Model model = learn::read_model(o.model);
  const FactorSplit split(model.manifold(), o.inputs);
  const int width = split.input().ambient_dim();
  const Eigen::MatrixXd at = o.at ? inputs_of(*o.at, width) : inputs_of_csv(*o.at_csv, width);
  std::vector<TaskParameters<Manifold>> frames;
  if (o.frames) frames = learn::read_frames(*o.frames, model.manifold());
  if (model.task_parameterized && !o.frames)
    throw DataError(o.model + " is a task-parameterized model: give the new situation's frames "
                    "(--frames NEW.json)");
  learn::Reproduction r = learn::reproduce(model, o.inputs, at, frames);
  if (o.track) {
    TrackingOptions track;
    track.dt = time_step(o, at);
    track.control_cost = o.control_cost;
    std::optional<Eigen::VectorXd> start;
    if (o.start) start = start_of(*o.start, split.output());
    learn::track(r, track, start, o.horizon);
    std::printf("tracked: %s, cost %s (dt %s)\n", r.tracked->report.to_string().c_str(),
                format(r.tracked->cost).c_str(), format(track.dt).c_str());
  }
  int not_converged = 0;
  for (const ConvergenceReport& c : r.reports) not_converged += c.converged ? 0 : 1;
  io::write_file_atomically(o.out, o.out.ends_with(".json")
                                       ? json::dump(learn::reproduction_json(r)) + "\n"
                                       : learn::reproduction_csv(r));
  std::printf("wrote %s: %lld steps of %s given %s%s\n", o.out.c_str(),
              static_cast<long long>(at.cols()), split.output().key().c_str(),
              split.input().key().c_str(),
              not_converged ? (" (" + std::to_string(not_converged) + " did not converge)").c_str()
                            : "");
  return 0;
}

}  // namespace riemlab::app
