#include "tests/support/reference.hpp"

namespace riemlab::test {

namespace {
// Parsed on first use; a missing reference folder is an error, never a skipped test.
json::Value load(const char* file) {
  return json::parse_file(std::string(RIEMLAB_REFERENCE_DIR) + "/" + file);
}
}  // namespace

const json::Value& manifold_maps() {
  static const json::Value v = load("manifold_maps.json");
  return v;
}

const json::Value& statistics() {
  static const json::Value v = load("statistics.json");
  return v;
}

Eigen::VectorXd to_vector(const json::Value& v) {
  const std::vector<double> xs = v.numbers();
  return Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
}

Eigen::MatrixXd to_matrix(const json::Value& v) {
  const std::vector<std::vector<double>> rows = v.matrix();
  Eigen::MatrixXd m(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j];
  return m;
}

std::string source_path(const std::string& relative) {
  return std::string(RIEMLAB_SOURCE_DIR) + "/" + relative;
}

}  // namespace riemlab::test
