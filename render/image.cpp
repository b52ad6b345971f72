#include "render/image.hpp"

#include <stdexcept>
#include <string_view>

#include "engine/io/output_file.hpp"

#include "render/png_encoder.hpp"

namespace riemlab::render {

std::vector<std::uint8_t> encode_png(const Image& image) {
  return encode_png_with(image, PngSettings{});  // libpng, "up" filter, zlib level 2
}

void write_png(const std::filesystem::path& path, const Image& image) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  io::OutputFile out(path.string());
  out.write(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  out.commit();
}

}  // namespace riemlab::render
