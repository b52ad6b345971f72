#include "render/png_encoder.hpp"

#include <png.h>

#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace riemlab::render {
namespace {

// libpng reports errors by longjmp. Nothing between the setjmp below and libpng's calls has a
// destructor: the output vector lives in the caller, errors are copied into a fixed buffer.
struct Sink {
  std::vector<std::uint8_t>* bytes;
  bool out_of_memory;
  char error[200];
};

void write_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->bytes->insert(sink->bytes->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    sink->out_of_memory = true;
    png_error(png, "out of memory");
  }
}

void flush_nothing(png_structp) {}

void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::strncpy(sink->error, message, sizeof sink->error - 1);
  sink->error[sizeof sink->error - 1] = '\0';
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// Returns false on a libpng error (its message in sink.error).
bool encode(const Image& image, const PngSettings& settings, png_bytepp rows, Sink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) {
    std::strcpy(sink.error, "cannot create the write structure");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::strcpy(sink.error, "cannot create the info structure");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, write_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, settings.up_filter ? PNG_FILTER_UP : PNG_FILTER_NONE);
  png_set_compression_level(png, settings.zlib_level);
  png_set_compression_buffer_size(png, 1 << 18);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_png_with(const Image& image, const PngSettings& settings) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument("encode_png: image size " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " does not match its " +
                                std::to_string(image.rgba.size()) + " bytes of pixels");
  }
  if (settings.zlib_level < 0 || settings.zlib_level > 9)
    throw std::invalid_argument("encode_png: zlib level must be in [0, 9], got " +
                                std::to_string(settings.zlib_level));
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    // libpng only reads the rows; its API takes them non-const.
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));
  }
  std::vector<std::uint8_t> bytes;
  bytes.reserve(image.rgba.size() / 8);
  Sink sink{&bytes, false, {}};
  if (!encode(image, settings, rows.data(), sink)) {
    if (sink.out_of_memory) throw std::bad_alloc();
    throw std::runtime_error(std::string("encode_png: libpng failed: ") + sink.error);
  }
  return bytes;
}

}  // namespace riemlab::render
