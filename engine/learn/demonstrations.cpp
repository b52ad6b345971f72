// Demonstrations and their CSV file (demonstrations.hpp).
#include "engine/learn/demonstrations.hpp"

#include <cstdio>
#include <limits>
#include <cmath>
#include <ostream>
#include <unordered_map>

#include "engine/errors.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/input_file.hpp"
#include "engine/learn/number_output.hpp"

namespace riemlab::learn {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The NAME of a first line "# manifold: NAME", if there is one.
std::optional<std::string> manifold_comment(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  const std::string_view first = trim(text.substr(0, text.find('\n')));
  if (!first.starts_with('#')) return std::nullopt;
  const std::string_view body = trim(first.substr(1));
  if (!body.starts_with("manifold:")) return std::nullopt;
  return std::string(trim(body.substr(9)));
}

Manifold chosen_manifold(std::string_view text, const std::string& source,
                         const std::optional<Manifold>& given) {
  const std::optional<std::string> named = manifold_comment(text);
  if (!named && !given)
    throw csv::ParseError(source, 1, "no manifold given: write '# manifold: NAME' (e.g. "
                          "R1xR3xS3) as the first line, or give one (--manifold)");
  if (!named) return *given;
  Manifold from_file = [&] {
    try {
      return Manifold::parse(*named);
    } catch (const DimensionError& e) {
      throw csv::ParseError(source, 1, e.what());
    }
  }();
  if (given && !(*given == from_file))
    throw csv::ParseError(source, 1, "the file says '# manifold: " + from_file.key() +
                          "' but " + given->key() + " was asked for");
  return from_file;
}

std::string layout_of(const Manifold& m) {
  std::string out;
  for (int i = 0; i < m.factor_count(); ++i)
    out += (i ? ", " : "") + m.factor(i).name() + ": " +
           std::to_string(m.factor(i).ambient_dim());
  return out;
}

// What to check on one factor of every sample.
struct FactorColumns {
  int first;        // its first coordinate
  int size;
  bool sphere;      // S^2 or S^3: unit norm
  bool quaternion;  // S^3: sign continuity
};

struct Reader {
  const csv::Table& table;
  const Manifold& manifold;
  std::size_t demo_column;
  std::vector<std::size_t> coordinate_columns;
  std::vector<FactorColumns> factors;
  int normalised = 0;

  std::string column_names(const FactorColumns& f) const {
    const auto& h = table.header;
    std::string out = "'" + h[coordinate_columns[f.first]] + "'";
    if (f.size > 1) out += "..'" + h[coordinate_columns[f.first + f.size - 1]] + "'";
    return out + " (columns " + std::to_string(coordinate_columns[f.first] + 1) + "-" +
           std::to_string(coordinate_columns[f.first + f.size - 1] + 1) + ")";
  }

  Eigen::VectorXd sample(const csv::Row& row) {
    Eigen::VectorXd x(coordinate_columns.size());
    for (std::size_t k = 0; k < coordinate_columns.size(); ++k) {
      x[k] = table.number(row, coordinate_columns[k]);
      if (!(std::abs(x[k]) <= kMaxMagnitude))
        throw csv::ParseError(table.source, row.line,
                              "column '" + table.header[coordinate_columns[k]] + "' (" +
                                  std::to_string(coordinate_columns[k] + 1) + "): " +
                                  format(x[k]) + " is beyond +-" + format(kMaxMagnitude));
    }
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const FactorColumns& f = factors[i];
      if (!f.sphere) continue;
      auto part = x.segment(f.first, f.size);
      const double norm = part.norm();
      if (!(std::abs(norm - 1.0) <= kSphereNormTolerance))
        throw csv::ParseError(table.source, row.line,
                              column_names(f) + ": the point of " + manifold.factor(i).name() +
                                  " (factor " + std::to_string(i) + ") has norm " + format(norm) +
                                  ", which must be 1 within " + format(kSphereNormTolerance));
      // Off by more than rounding (4 ulp, as Manifold::project judges): normalised, counted.
      if (std::abs(norm - 1.0) > 4.0 * std::numeric_limits<double>::epsilon()) {
        part /= norm;
        ++normalised;
      }
    }
    return x;
  }
};

std::vector<FactorColumns> factor_columns(const Manifold& m) {
  std::vector<FactorColumns> out;
  for (int i = 0; i < m.factor_count(); ++i) {
    const std::string& name = m.factor(i).name();
    out.push_back({m.point_offset(i), m.factor(i).ambient_dim(), name == "S2" || name == "S3",
                   name == "S3"});
  }
  return out;
}

// prefix followed by n ("r3", "_1"; snprintf: GCC 12 warns -Wstringop-overflow falsely on
// "r" + std::to_string(n)).
std::string numbered(const char* prefix, long long n) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s%lld", prefix, n);
  return buffer;
}

}  // namespace

Eigen::Index DemonstrationSet::samples() const {
  Eigen::Index n = 0;
  for (const Demonstration& d : demos) n += d.points.cols();
  return n;
}

Eigen::MatrixXd DemonstrationSet::all_points() const {
  std::vector<std::size_t> all(demos.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return points_of(all);
}

Eigen::MatrixXd DemonstrationSet::points_of(const std::vector<std::size_t>& which) const {
  Eigen::Index n = 0;
  for (std::size_t d : which) n += demos.at(d).points.cols();
  Eigen::MatrixXd out(manifold.ambient_dim(), n);
  Eigen::Index at = 0;
  for (std::size_t d : which) {
    out.middleCols(at, demos[d].points.cols()) = demos[d].points;
    at += demos[d].points.cols();
  }
  return out;
}

DemonstrationSet parse_demonstrations_csv(std::string_view text, std::string source,
                                          const std::optional<Manifold>& manifold) {
  const Manifold m = chosen_manifold(text, source, manifold);
  const csv::Table table = csv::parse(text, source);
  std::optional<std::size_t> demo_column;
  std::vector<std::size_t> coordinates;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (table.header[c] == "demo") {
      if (demo_column)
        throw csv::ParseError(source, table.header_line, "two columns are named 'demo' (" +
                              std::to_string(*demo_column + 1) + " and " +
                              std::to_string(c + 1) + ")");
      demo_column = c;
    } else {
      coordinates.push_back(c);
    }
  }
  if (!demo_column)
    throw csv::ParseError(source, table.header_line,
                          "the header has no column named 'demo' (the demonstration's label)");
  if (static_cast<int>(coordinates.size()) != m.ambient_dim())
    throw csv::ParseError(source, table.header_line,
                          "the header has " + std::to_string(coordinates.size()) +
                              " coordinate columns besides 'demo'; a point of " + m.key() +
                              " has " + std::to_string(m.ambient_dim()) + " (" + layout_of(m) +
                              ", in order)");
  if (table.rows.empty()) throw csv::ParseError(source, table.header_line, "no samples");
  if (table.rows.size() > kMaxSamples)
    throw csv::ParseError(source, table.rows[kMaxSamples].line,
                          "more than " + std::to_string(kMaxSamples) + " samples");

  Reader reader{table, m, *demo_column, coordinates, factor_columns(m)};
  DemonstrationSet set{m, {}, {}, source};
  for (std::size_t c : coordinates) set.columns.push_back(table.header[c]);
  std::unordered_map<std::string, std::size_t> index;
  std::vector<std::vector<Eigen::VectorXd>> samples;
  for (const csv::Row& row : table.rows) {
    const std::string& label = row.fields[*demo_column];
    if (label.empty())
      throw csv::ParseError(source, row.line, "column 'demo' (" +
                            std::to_string(*demo_column + 1) + ") is empty");
    auto [it, added] = index.emplace(label, set.demos.size());
    if (added) {
      if (set.demos.size() == kMaxDemonstrations)
        throw csv::ParseError(source, row.line, "more than " +
                              std::to_string(kMaxDemonstrations) + " demonstrations");
      set.demos.push_back({label, {}, {}});
      samples.emplace_back();
    }
    Eigen::VectorXd x = reader.sample(row);
    std::vector<Eigen::VectorXd>& seen = samples[it->second];
    if (!seen.empty())  // q and -q: keep each quaternion on the side of the previous one
      for (const FactorColumns& f : reader.factors)
        if (f.quaternion && x.segment(f.first, 4).dot(seen.back().segment(f.first, 4)) < 0.0) {
          x.segment(f.first, 4) *= -1.0;
          ++set.sign_flips;
        }
    seen.push_back(std::move(x));
    set.demos[it->second].lines.push_back(row.line);
  }
  for (std::size_t d = 0; d < set.demos.size(); ++d) {
    Eigen::MatrixXd& p = set.demos[d].points;
    p.resize(m.ambient_dim(), static_cast<Eigen::Index>(samples[d].size()));
    for (std::size_t i = 0; i < samples[d].size(); ++i) p.col(i) = samples[d][i];
  }
  set.normalised = reader.normalised;
  return set;
}

DemonstrationSet read_demonstrations_csv(const std::string& path,
                                         const std::optional<Manifold>& manifold) {
  return parse_demonstrations_csv(io::read_input_file(path, io::kMaxCsvBytes, "a CSV file"), path,
                                  manifold);
}

std::vector<std::string> default_columns(const Manifold& m) {
  std::vector<std::string> out;
  for (int i = 0; i < m.factor_count(); ++i) {
    const std::string& kind = m.factor(i).name();
    const std::string suffix = m.factor_count() > 1 ? numbered("_", i) : "";
    if (kind == "S2") {
      for (const char* c : {"x", "y", "z"}) out.push_back(c + suffix);
    } else if (kind == "S3") {
      for (const char* c : {"qw", "qx", "qy", "qz"}) out.push_back(c + suffix);
    } else {
      for (int k = 1; k <= m.factor(i).ambient_dim(); ++k)
        out.push_back(numbered("r", k) + suffix);
    }
  }
  return out;
}

void write_demonstrations_csv(std::ostream& out, const DemonstrationSet& set,
                              const std::vector<std::string>& comments) {
  out << "# manifold: " << set.manifold.key() << '\n';
  for (const std::string& c : comments) out << "# " << c << '\n';
  const std::vector<std::string> names =
      set.columns.empty() ? default_columns(set.manifold) : set.columns;
  out << "demo";
  for (const std::string& n : names) out << ',' << n;
  out << '\n';
  for (const Demonstration& d : set.demos)
    for (Eigen::Index i = 0; i < d.points.cols(); ++i) {
      out << d.label;
      for (Eigen::Index k = 0; k < d.points.rows(); ++k) out << ',' << shortest(d.points(k, i));
      out << '\n';
    }
}

}  // namespace riemlab::learn
