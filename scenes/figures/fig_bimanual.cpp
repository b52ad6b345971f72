#include "scenes/figures/fig_bimanual.hpp"

#include <filesystem>
#include <span>
#include <string>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/errors.hpp"

namespace riemlab::figures {

std::shared_ptr<const BimanualData> read_bimanual_data(const json::Value& parameters) {
  auto out = std::make_shared<BimanualData>();
  BimanualData& data = *out;
  const json::Value* v = parameters.find("data");
  if (v == nullptr) {
    data.path = bimanual::bundled_pouring_csv_path();
  } else {
    const std::filesystem::path given = v->string();
    if (given.empty()) throw json::TypeError(v->path() + ": expected a CSV path, got an empty string");
    // The source root is two levels above assets/figures.
    data.path = given.is_absolute() ? given.string()
                                    : (default_figure_dir().parent_path().parent_path() / given).string();
  }
  const std::string where = (v ? v->path() : std::string("parameters.data (default)")) + ": '" +
                            data.path + "'";
  if (!std::filesystem::is_regular_file(data.path))
    throw json::TypeError(where + ": no such file (a CSV of demonstrations, docs/bimanual.md)");
  try {
    data.demonstrations = bimanual::read_pouring_csv(data.path);
  } catch (const std::exception& e) {
    throw json::TypeError(where + ": " + e.what());
  }
  return out;
}

std::string fitted_demonstrations(const BimanualData& data, bool one_left_out) {
  const std::size_t n = data.demonstrations.size();
  return one_left_out ? "the Gaussian on ℬ of the other " + std::to_string(n - 1) + " demonstrations"
                      : "the Gaussian on ℬ of all " + std::to_string(n) + " demonstrations";
}

std::string fitted_poses(const BimanualData& data) {
  std::size_t poses = 0;
  for (const bimanual::Demonstration& d : data.demonstrations) poses += d.poses.size();
  const std::string digits = std::to_string(poses);
  std::string grouped;  // by thousands: 1,800 (appended: GCC 12 warns -Wstringop-overflow on insert)
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) grouped += ',';
    grouped += digits[i];
  }
  return "the Gaussian on ℬ of all " + grouped + " poses";
}

Estimate<bimanual::Bimanual> fit_bimanual_model(const std::vector<bimanual::Demonstration>& demos,
                                                int excluded) {
  std::vector<const bimanual::Demonstration*> used;
  for (const bimanual::Demonstration& d : demos)
    if (d.id != excluded) used.push_back(&d);
  if (used.empty()) throw DataError("no demonstration left to fit the pose model to");
  return bimanual::fit_pose_model(std::span<const bimanual::Demonstration* const>(used));
}

}  // namespace riemlab::figures
