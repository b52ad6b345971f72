// Fuzz target: the bimanual demonstrations CSV (engine/bimanual/pouring_csv.hpp, docs/bimanual.md),
// read as `riemlab crossval --data` and the bimanual figures read it, then the pose model fitted
// to what was read (the Gaussian on R3 x S3 x R3 x S3 the figures and the cross-validation fit).
// Promises: a bad file is a csv::ParseError naming the line; data that read fit or fail with an
// engine error (riemlab::Error) that says why.
#include <span>
#include <string>
#include <vector>

#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/io/csv.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input) {
  std::vector<bimanual::Demonstration> demos;
  try {
    demos = bimanual::parse_pouring_csv(input, "fuzz.csv");
  } catch (const csv::ParseError& e) {
    if (std::string(e.what()).rfind("fuzz.csv:", 0) != 0) {
      broken_promise(std::string("a CSV error that does not name the line: ") + e.what());
    }
    return error_outcome(e.what());
  }
  std::size_t samples = 0;
  std::vector<const bimanual::Demonstration*> used;
  for (const bimanual::Demonstration& d : demos) {
    samples += d.poses.size();
    used.push_back(&d);
  }
  try {
    const auto fit = bimanual::fit_pose_model(std::span<const bimanual::Demonstration* const>(used));
    if (!fit.gaussian.mean().allFinite() || !fit.gaussian.covariance().allFinite()) {
      broken_promise("the pose model fitted is not finite");
    }
  } catch (const riemlab::Error& e) {
    return "ok: " + std::to_string(demos.size()) + " demonstrations, " + std::to_string(samples) +
           " samples; the model: " + error_outcome(e.what());
  }
  return "ok: " + std::to_string(demos.size()) + " demonstrations, " + std::to_string(samples) +
         " samples, model fitted";
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_ENTRY_POINT
