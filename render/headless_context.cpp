#include "render/headless_context.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include "render/egl_api.hpp"
#include "render/egl_context.hpp"
#include "render/osmesa_api.hpp"
#include "render/osmesa_context.hpp"

namespace riemlab::render {
namespace {

constexpr const char* kVariable = "RIEMLAB_HEADLESS";

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string why_not_built(HeadlessBackend backend) {
  return backend == HeadlessBackend::osmesa
             ? "riemlab was built without OSMesa (libosmesa6-dev was not found when it was configured)"
             : "riemlab was built without EGL (libegl-dev was not found when it was configured)";
}

std::unique_ptr<GlContext> make(HeadlessBackend backend) {
  if (backend == HeadlessBackend::osmesa) return std::make_unique<OsmesaContext>();
  return std::make_unique<EglContext>();
}

std::optional<std::string_view> variable() {
  const char* v = std::getenv(kVariable);
  if (v == nullptr) return std::nullopt;
  return std::string_view(v);
}

}  // namespace

std::string_view headless_name(HeadlessBackend backend) {
  return backend == HeadlessBackend::osmesa ? "OSMesa" : "EGL";
}

bool headless_built(HeadlessBackend backend) {
  return backend == HeadlessBackend::osmesa ? osmesa::available() : egl::available();
}

HeadlessPlan plan_headless(std::optional<std::string_view> value, bool osmesa_built, bool egl_built) {
  HeadlessPlan plan;
  const std::string v = value ? lower(*value) : std::string();
  if (v.empty() || v == "auto") {
    if (osmesa_built) plan.order.push_back(HeadlessBackend::osmesa);
    if (egl_built) plan.order.push_back(HeadlessBackend::egl);
    return plan;
  }
  plan.forced = true;
  if (v == "osmesa") {
    if (osmesa_built) plan.order.push_back(HeadlessBackend::osmesa);
  } else if (v == "egl") {
    if (egl_built) plan.order.push_back(HeadlessBackend::egl);
  } else {
    throw std::invalid_argument(std::string(kVariable) + "='" + std::string(*value) +
                                "': expected osmesa or egl (or unset: OSMesa where present, else EGL)");
  }
  return plan;
}

HeadlessPlan headless_plan() {
  return plan_headless(variable(), headless_built(HeadlessBackend::osmesa), headless_built(HeadlessBackend::egl));
}

std::unique_ptr<GlContext> make_headless_context() {
  const HeadlessPlan plan = headless_plan();
  if (plan.order.empty()) {
    if (plan.forced) {
      const bool osmesa = lower(variable().value_or("")) == "osmesa";
      throw std::runtime_error(std::string(kVariable) + "=" + std::string(*variable()) + ": " +
                               why_not_built(osmesa ? HeadlessBackend::osmesa : HeadlessBackend::egl));
    }
    throw std::runtime_error("riemlab was built with neither OSMesa nor EGL: no headless rendering");
  }
  std::string failures;
  for (const HeadlessBackend backend : plan.order) {
    try {
      return make(backend);
    } catch (const std::runtime_error& e) {
      failures += (failures.empty() ? "" : "; ") + std::string(headless_name(backend)) + ": " + e.what();
    }
  }
  throw std::runtime_error("no headless GL context (" + failures + ")");
}

std::string describe_headless_choice() {
  std::string built;
  for (const HeadlessBackend b : {HeadlessBackend::osmesa, HeadlessBackend::egl})
    if (headless_built(b)) built += (built.empty() ? "" : " and ") + std::string(headless_name(b));
  std::string now;
  try {
    const HeadlessPlan plan = headless_plan();
    if (plan.order.empty()) {
      now = plan.forced ? "none: " + std::string(kVariable) + " names a backend riemlab was built without" : "none";
    } else {
      now = std::string(headless_name(plan.order.front()));
      if (plan.forced) now += " (" + std::string(kVariable) + ")";
      else if (plan.order.size() > 1) now += ", EGL if OSMesa cannot make a context";
    }
  } catch (const std::invalid_argument& e) {
    now = std::string("none: ") + e.what();
  }
  return "headless rendering: " + now + "\n" +
         "  built with " + (built.empty() ? std::string("neither OSMesa nor EGL") : built) +
         "; RIEMLAB_HEADLESS=osmesa|egl chooses one, unset: OSMesa where present, else EGL\n";
}

}  // namespace riemlab::render
