// Which offscreen GL provider draws riemlab's pictures without a display (riemlab figures,
// riemlab render, the tests, the Python module), chosen at run time from those riemlab was built
// with (render/CMakeLists.txt builds each whose library it finds):
//   - RIEMLAB_HEADLESS unset, empty or "auto": OSMesa where it is built in and makes a context
//     (Debian 12), EGL otherwise (a Mesa of 25.1 or later has no OSMesa);
//   - RIEMLAB_HEADLESS=osmesa or egl: that one only, an error if it cannot make a context;
//   - any other value: an error naming the variable and its values.
// Both give the same pictures on llvmpipe (docs/figures.md, "Headless rendering").
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/gl_context.hpp"

namespace riemlab::render {

enum class HeadlessBackend { osmesa, egl };

// "OSMesa", "EGL".
std::string_view headless_name(HeadlessBackend backend);

// Whether riemlab was built with the backend.
bool headless_built(HeadlessBackend backend);

// The backends to try, in order, for a value of RIEMLAB_HEADLESS (nullopt: unset) and the
// backends built in. `forced`: the variable named one. Throws std::invalid_argument naming the
// variable for a value other than "", "auto", "osmesa" and "egl" (in any case). `order` is empty
// when no backend is built in, or the one asked for is not.
struct HeadlessPlan {
  std::vector<HeadlessBackend> order;
  bool forced = false;
};
HeadlessPlan plan_headless(std::optional<std::string_view> variable, bool osmesa_built, bool egl_built);

// The plan for this process's environment and build.
HeadlessPlan headless_plan();

// A current context from the first backend of headless_plan() that makes one. Throws
// std::invalid_argument for a bad RIEMLAB_HEADLESS, std::runtime_error saying what each backend
// tried reported (or that the asked-for one is not built in).
std::unique_ptr<GlContext> make_headless_context();

// What --help says about it, one line per item, without making a context: the rule, what this
// run would use, and what is built in.
std::string describe_headless_choice();

}  // namespace riemlab::render
