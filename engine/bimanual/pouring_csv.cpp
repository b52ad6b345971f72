#include "engine/bimanual/pouring_csv.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>

#include "engine/io/assets.hpp"
#include "engine/io/csv.hpp"

namespace riemlab::bimanual {

namespace {

constexpr std::size_t kColumns = 17;
constexpr std::size_t kFirstPoseColumn = 3;  // xL1

int identifier(const csv::Table& table, const csv::Row& row, std::size_t column) {
  const long long v = table.integer(row, column);
  if (v < 0 || v > 1'000'000'000)
    throw csv::ParseError(table.source, row.line,
                          "column " + std::to_string(column + 1) + " (" + table.header[column] +
                              "): " + std::to_string(v) + " must be an integer in [0, 1e9]");
  return static_cast<int>(v);
}

// Field `column` of `row` as a number within +-kMaxMagnitude. A finite but absurd value (1e300 m)
// would pass as a number and only fail later, as a non-finite step of a fit naming no row.
double bounded_number(const csv::Table& table, const csv::Row& row, std::size_t column) {
  const double x = table.number(row, column);
  if (!(std::abs(x) <= kMaxMagnitude))
    throw csv::ParseError(table.source, row.line,
                          "column " + std::to_string(column + 1) + " (" + table.header[column] +
                              "): " + format(x) + " is outside [-" + format(kMaxMagnitude) + ", " +
                              format(kMaxMagnitude) + "] (t in s, positions in m)");
  return x;
}

// Reads the quaternion of `hand` at pose[offset..offset+3], normalising a small deviation.
void normalise_quaternion(const csv::Table& table, const csv::Row& row, Pose& pose, int offset,
                          const char* hand) {
  const double norm = pose.segment<4>(offset).norm();
  if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance))
    throw csv::ParseError(table.source, row.line,
                          std::string("the ") + hand + " quaternion " +
                              format(Eigen::Vector4d(pose.segment<4>(offset))) + " has norm " +
                              format(norm) + ", not 1 within " + format(kQuaternionNormTolerance));
  pose.segment<4>(offset) /= norm;
}

}  // namespace

const std::vector<std::string>& pouring_csv_header() {
  static const std::vector<std::string> header = {
      "demo", "location", "t",   "xL1", "xL2", "xL3", "qLw", "qLx", "qLy",
      "qLz",  "xR1",      "xR2", "xR3", "qRw", "qRx", "qRy", "qRz"};
  return header;
}

namespace {

std::vector<Demonstration> demonstrations_from(const csv::Table& table) {
  table.require_header(pouring_csv_header());
  static_assert(Bimanual::kAmbientDim + kFirstPoseColumn == kColumns);

  std::vector<Demonstration> demos;
  std::set<int> finished;  // demos whose rows have ended
  for (const csv::Row& row : table.rows) {
    const int id = identifier(table, row, 0);
    const int location = identifier(table, row, 1);
    const double t = bounded_number(table, row, 2);
    Pose pose;
    for (int j = 0; j < Bimanual::kAmbientDim; ++j)
      pose[j] = bounded_number(table, row, kFirstPoseColumn + static_cast<std::size_t>(j));
    normalise_quaternion(table, row, pose, Bimanual::kPointOffset[kLeftOrientation], "left");
    normalise_quaternion(table, row, pose, Bimanual::kPointOffset[kRightOrientation], "right");

    if (demos.empty() || demos.back().id != id) {
      if (!demos.empty()) finished.insert(demos.back().id);
      if (finished.count(id))
        throw csv::ParseError(table.source, row.line,
                              "demo " + std::to_string(id) + " appears again after other demos "
                              "(the rows of a demonstration must be contiguous)");
      demos.push_back(Demonstration{id, location, {}, {}});
    }
    Demonstration& demo = demos.back();
    if (demo.location != location)
      throw csv::ParseError(table.source, row.line,
                            "demo " + std::to_string(id) + " changes location from " +
                                std::to_string(demo.location) + " to " + std::to_string(location));
    if (!demo.time.empty() && !(t > demo.time.back()))
      throw csv::ParseError(table.source, row.line,
                            "t = " + format(t) + " does not increase (previous sample of demo " +
                                std::to_string(id) + ": t = " + format(demo.time.back()) + ")");
    demo.time.push_back(t);
    demo.poses.push_back(pose);
  }
  if (demos.empty())
    throw csv::ParseError(table.source, table.header_line, "no data rows after the header");
  return demos;
}

}  // namespace

std::string bundled_pouring_csv_path() {
  return (io::assets_dir() / "bimanual" / "pouring.csv").string();
}

std::vector<Demonstration> parse_pouring_csv(std::string_view text, std::string source_name) {
  return demonstrations_from(csv::parse(text, std::move(source_name)));
}

std::vector<Demonstration> read_pouring_csv(const std::string& path) {
  return demonstrations_from(csv::read_file(path));
}

void write_pouring_csv(std::ostream& out, const std::vector<Demonstration>& demos,
                       const std::vector<std::string>& comment) {
  for (const std::string& line : comment) out << "# " << line << '\n';
  const auto& header = pouring_csv_header();
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
  out << '\n';
  char buffer[64];
  for (const Demonstration& d : demos) {
    if (d.time.size() != d.poses.size())
      throw DimensionError("write_pouring_csv: demo " + std::to_string(d.id) + " has " +
                           std::to_string(d.time.size()) + " times for " +
                           std::to_string(d.poses.size()) + " poses");
    for (std::size_t k = 0; k < d.poses.size(); ++k) {
      out << d.id << ',' << d.location;
      std::snprintf(buffer, sizeof buffer, ",%.4f", d.time[k]);
      out << buffer;
      const Pose& p = d.poses[k];
      for (int j = 0; j < Bimanual::kAmbientDim; ++j) {
        const bool quaternion = (j >= 3 && j < 7) || j >= 10;
        std::snprintf(buffer, sizeof buffer, quaternion ? ",%.8f" : ",%.6f", p[j]);
        out << buffer;
      }
      out << '\n';
    }
  }
}

}  // namespace riemlab::bimanual
