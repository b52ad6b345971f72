// Reading back the files of `riemlab reproduce` (learn::reproduction_csv / reproduction_json,
// engine/learn/reproduce.hpp) for a show figure: show_input.hpp.
#include <string>
#include <vector>

#include "app/show/show_input.hpp"
#include "engine/errors.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/json.hpp"

namespace riemlab::show {
namespace {

// At most this many steps are drawn (riemlab reproduce writes up to 1,000,000).
constexpr std::size_t kMaxSteps = 100'000;

// A point of `m` from `values`, checked (on the manifold, within the sphere tolerance) and
// projected exactly onto it; `where` names it in the error.
Eigen::VectorXd point_of(const Manifold& m, const std::vector<double>& values, const std::string& where) {
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  try {
    m.check_point(x, where);
  } catch (const Error& e) {
    throw DataError(where + ": " + e.what());
  }
  return m.project(x);
}

// A covariance of the output at `mean`, row-major in `values`, checked (symmetric positive
// definite: it is drawn as ellipses and bands).
Eigen::MatrixXd covariance_of(const Manifold& output, const Eigen::VectorXd& mean,
                              const std::vector<double>& values, const std::string& where) {
  const int d = output.dim();
  Eigen::MatrixXd c(d, d);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) c(i, j) = values[static_cast<std::size_t>(i * d + j)];
  try {
    (void)Gaussian<Manifold>(output, mean, c);
  } catch (const Error& e) {
    throw DataError(where + ": " + e.what());
  }
  return c;
}

learn::Reproduction empty_reproduction(const FactorSplit& split, std::size_t steps) {
  learn::Reproduction r{split, Eigen::MatrixXd(split.input().ambient_dim(), static_cast<Eigen::Index>(steps)),
                        Eigen::MatrixXd(split.output().ambient_dim(), static_cast<Eigen::Index>(steps)), {}, {}, std::nullopt};
  return r;
}

learn::Reproduction read_json(const std::string& path, const Manifold& m) {
  const json::Value v = json::parse_file(path);
  try {
    const std::string manifold = v["manifold"].string();
    if (manifold != m.key())
      throw v["manifold"].error("the reproduction is on " + manifold + ", the model on " + m.key());
    std::vector<int> inputs;
    for (const json::Value& f : v["inputs"].as_array()) inputs.push_back(f.integer());
    const FactorSplit split(m, inputs);
    const json::Value& steps = v["steps"];
    if (!steps.is_array() || steps.size() == 0 || steps.size() > kMaxSteps)
      throw steps.error("expected 1 to " + std::to_string(kMaxSteps) + " steps");
    learn::Reproduction r = empty_reproduction(split, steps.size());
    const int d = split.output().dim();
    for (std::size_t s = 0; s < steps.size(); ++s) {
      const json::Value& step = steps.at(s);
      const auto col = static_cast<Eigen::Index>(s);
      r.inputs.col(col) = point_of(split.input(), step["input"].numbers(split.input().ambient_dim()), step["input"].path());
      r.means.col(col) = point_of(split.output(), step["mean"].numbers(split.output().ambient_dim()), step["mean"].path());
      std::vector<double> flat;
      const std::vector<std::vector<double>> rows = step["covariance"].matrix();
      if (rows.size() != static_cast<std::size_t>(d) || rows.front().size() != static_cast<std::size_t>(d))
        throw step["covariance"].error("expected a " + std::to_string(d) + " x " + std::to_string(d) + " matrix");
      for (const auto& row : rows) flat.insert(flat.end(), row.begin(), row.end());
      r.covariances.push_back(covariance_of(split.output(), r.means.col(col), flat, step["covariance"].path()));
      ConvergenceReport report;
      report.iterations = step.contains("iterations") ? step["iterations"].integer() : 0;
      report.converged = step.bool_or("converged", true);
      r.reports.push_back(report);
    }
    return r;
  } catch (const json::TypeError& e) {
    throw json::TypeError(json::located(path, e), e.line);
  } catch (const Error& e) {  // a bad split, a point off the manifold, a covariance
    throw DataError(path + ": " + e.what());
  }
}

learn::Reproduction read_csv(const std::string& path, const Manifold& m, const std::vector<int>& inputs) {
  const csv::Table table = csv::read_file(path);
  FactorSplit split = [&] {
    try {
      return FactorSplit(m, inputs);
    } catch (const DimensionError& e) {
      throw DataError(path + ": --inputs: " + e.what());
    }
  }();
  const int in = split.input().ambient_dim(), out = split.output().ambient_dim(), d = split.output().dim();
  const std::size_t expected = static_cast<std::size_t>(in + out + d * d);
  if (table.header.size() != expected)
    throw csv::ParseError(path, table.header_line,
                          std::to_string(table.header.size()) + " columns, but a reproduction of " +
                              split.output().key() + " given " + split.input().key() + " on " + m.key() +
                              " has " + std::to_string(expected) + " (in_*, mean_*, cov_i_j; --inputs names "
                              "the input factors)");
  if (table.rows.empty() || table.rows.size() > kMaxSteps)
    throw csv::ParseError(path, table.header_line, "expected 1 to " + std::to_string(kMaxSteps) + " steps");
  learn::Reproduction r = empty_reproduction(split, table.rows.size());
  for (std::size_t s = 0; s < table.rows.size(); ++s) {
    const csv::Row& row = table.rows[s];
    std::vector<double> values(expected);
    for (std::size_t c = 0; c < expected; ++c) values[c] = table.number(row, c);
    const std::string where = path + ":" + std::to_string(row.line);
    const auto col = static_cast<Eigen::Index>(s);
    r.inputs.col(col) = point_of(split.input(), {values.begin(), values.begin() + in}, where + ": in_*");
    r.means.col(col) = point_of(split.output(), {values.begin() + in, values.begin() + in + out}, where + ": mean_*");
    r.covariances.push_back(covariance_of(split.output(), r.means.col(col), {values.begin() + in + out, values.end()},
                                          where + ": cov_*"));
    r.reports.push_back(ConvergenceReport{});
    r.reports.back().converged = true;
  }
  return r;
}

}  // namespace

learn::Reproduction read_reproduction(const std::string& path, const Manifold& m,
                                      const std::vector<int>& inputs) {
  if (path.ends_with(".json")) return read_json(path, m);
  if (path.ends_with(".csv")) return read_csv(path, m, inputs);
  throw DataError(path + ": a reproduction is a .csv or a .json file (riemlab reproduce -o)");
}

}  // namespace riemlab::show
