#include "app/figures/figure_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

#include "engine/io/output_file.hpp"

namespace riemlab::figures {
namespace fs = std::filesystem;

void prepare_output_dir(const fs::path& dir) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    throw std::runtime_error("output folder " + dir.string() + " is not a folder");
  fs::create_directories(dir, error);
  if (error)
    throw std::runtime_error("cannot create output folder " + dir.string() + ": " + error.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("cannot write into output folder " + dir.string() + ": " +
                             std::strerror(errno));
}

fs::path write_figure(const fs::path& dir, const Figure& figure, const render::Image& image) {
  const std::vector<std::uint8_t> png = render::encode_png(image);
  const fs::path png_path = dir / (figure.name + ".png");
  const fs::path json_path = dir / (figure.name + ".json");
  // Both written and flushed before either is renamed; the numbers first, and taken back if the
  // picture then cannot take its name: no NAME.json without its NAME.png.
  io::OutputFile png_file(png_path.string()), json_file(json_path.string());
  png_file.write(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  json_file.write(json::dump(figure.numbers, 2) + "\n");
  png_file.finish();
  json_file.commit();
  try {
    png_file.commit();
  } catch (...) {
    std::error_code ignored;
    fs::remove(json_path, ignored);
    throw;
  }
  return png_path;
}

fs::path write_svg(const fs::path& dir, const std::string& name, const std::string& svg) {
  const fs::path path = dir / (name + ".svg");
  io::write_file_atomically(path.string(), svg);
  return path;
}

}  // namespace riemlab::figures
