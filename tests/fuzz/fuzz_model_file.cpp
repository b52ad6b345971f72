// Fuzz target: a model file (engine/learn/model_file.hpp, docs/model-format.md) as `riemlab
// reproduce` and `riemlab show` read it, then GMR on factor 0 at one input when that is a split.
// Promises: a bad file is a json::ParseError or TypeError naming the place, or an engine error;
// a model read writes and reads back the same, bit for bit; GMR gives a finite answer or an
// engine error that says why.
#include <string>

#include "engine/io/json.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/mixture/gmr.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input) {
  learn::Model model;
  try {
    model = learn::model_from_json(json::parse(input, "fuzz.json"));
  } catch (const Error& e) {
    return error_outcome(e.what());
  }
  const std::string text = json::dump(learn::to_json(model));
  if (json::dump(learn::to_json(learn::model_from_json(json::parse(text, "again.json")))) != text)
    broken_promise("a model read does not write and read back the same");
  const std::string read = "ok: " + std::string(model.task_parameterized ? "TP-GMM" : "GMM") +
                           " of " + std::to_string(model.gmm().size()) + " components on " +
                           model.manifold().key();
  if (model.manifold().factor_count() < 2) return read;
  try {
    const int inputs[] = {0};
    const Gmr<Manifold> gmr(model.gmm(), inputs);
    const GmrResult<Manifold> r = gmr(model.gmm().component(0).mean().head(
        gmr.input().ambient_dim()));
    if (!r.gaussian.mean().allFinite()) broken_promise("GMR's mean is not finite");
  } catch (const Error& e) {
    return read + "; GMR: " + error_outcome(e.what());
  }
  return read + ", GMR answered";
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_ENTRY_POINT
