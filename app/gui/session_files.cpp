#include "app/gui/session_files.hpp"

#include <cstdio>
#include <exception>

#include "engine/io/json.hpp"
#include "render/image.hpp"

namespace riemlab::gui {

std::string write_screenshot(const std::string& path, const render::Image& image) {
  try {
    render::write_png(path, image);
    std::printf("riemlab gui: wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
    return {};
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riemlab gui: could not write the screenshot: %s\n", e.what());
    return std::string("could not write the screenshot: ") + e.what();
  }
}

bool write_exit_files(const GuiOptions& options, Explorer& explorer, const GlfwInput& input) {
  bool ok = true;
  const auto attempt = [&](const std::string& what, auto&& write) {
    try {
      write();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "riemlab gui: could not write the %s: %s\n", what.c_str(), e.what());
      ok = false;
    }
  };
  if (options.save_scene) attempt("scene", [&] { explorer.model().save(*options.save_scene); });
  if (options.save_model) attempt("model", [&] { explorer.model().save(*options.save_model); });
  if (options.state) {
    attempt("state", [&] { json::write_file_atomically(*options.state, json::dump(explorer.state()) + "\n"); });
  }
  if (options.record) {
    attempt("recorded events", [&] {
      json::write_file_atomically(*options.record, json::dump(events_to_json(input.recorded()), 1) + "\n");
    });
  }
  return ok;
}

}  // namespace riemlab::gui
