// Fig. 6's reproduction at a new location (bimanual_new_location.hpp): the generator's
// demonstration there, its reproduction by the Gaussian of every demonstration, its error beside
// the same model's over the demonstrated area, and how far outside that area it is.
#include "scenes/figures/bimanual_new_location.hpp"

#include <cstdint>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_generator.hpp"

namespace riemlab::figures::detail {
namespace {

using namespace riemlab::bimanual;

}  // namespace

NewLocationPlace read_new_location(const json::Value& p) {
  NewLocationPlace where;
  if (const json::Value* v = p.find("new_location")) where.place = read_vector(*v, 3);
  if (p.contains("new_location_seed")) {
    where.seed = read_integer_in(p["new_location_seed"], 0, 1 << 30);
    where.seed_given = true;
  }
  return where;
}

NewLocation reproduce_at_new_location(const NewLocationPlace& where, const BimanualData& data) {
  NewLocation n;
  n.place = where.place;
  n.seed = where.seed;
  n.demo = generate_pouring_demonstration_at(n.place, static_cast<std::uint64_t>(n.seed), 1000, -1);
  const Estimate<Bimanual> full = fit_bimanual_model(data.demonstrations);
  const RightOrientationModel full_model(full.gaussian);
  n.reproduction = reproduce(full_model, n.demo);
  for (double e : n.reproduction.rotation_error)
    n.error += e / static_cast<double>(n.reproduction.rotation_error.size());
  std::vector<const Demonstration*> all;
  for (const Demonstration& d : data.demonstrations) all.push_back(&d);
  n.inside_error = mean_rotation_error(full_model, all);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Demonstration& d : data.demonstrations) {
    const Eigen::Vector2d c = 0.5 * (left_position(d.poses.front()) + right_position(d.poses.front())).head<2>();
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  n.beyond = (n.place.head<2>() - n.place.head<2>().cwiseMax(lo).cwiseMin(hi)).norm();
  return n;
}

json::Value new_location_numbers(const NewLocation& n) {
  json::Value out;
  out.set("location_m", to_json(n.place));
  out.set("seed", n.seed);
  out.set("distance_outside_demonstrated_area_m", n.beyond);
  out.set("reference", "the demonstration the data's generator draws there (engine/bimanual/pouring_generator.hpp)");
  out.set("model", "the Gaussian fitted to every demonstration");
  out.set("mean_rotation_error_rad", n.error);
  out.set("mean_rotation_error_inside_rad", n.inside_error);
  out.set("reproduction", bimanual::to_json(n.reproduction));
  return out;
}

}  // namespace riemlab::figures::detail
