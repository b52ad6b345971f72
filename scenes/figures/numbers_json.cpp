#include "scenes/figures/numbers_json.hpp"

namespace riemlab::figures {

json::Value to_json(const ConvergenceReport& report) {
  json::Value out;
  out.set("converged", report.converged);
  out.set("iterations", report.iterations);
  out.set("final_step", report.final_step);
  json::Value::Array steps;
  for (double s : report.steps) steps.emplace_back(s);
  out.set("steps", json::Value(std::move(steps)));
  return out;
}

}  // namespace riemlab::figures
