#include "app/figures/figure_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

namespace riemlab::figures {
namespace fs = std::filesystem;

namespace {

fs::path temporary_for(const fs::path& path) {
  fs::path tmp = path;
  tmp += std::string(".tmp.") + std::to_string(::getpid());
  return tmp;
}

void write_bytes(const fs::path& path, std::string_view bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno));
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() &&
                  std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int error = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::error_code ignored;
    fs::remove(path, ignored);
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
  }
}

}  // namespace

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
  const std::string numbers = json::dump(figure.numbers, 2) + "\n";
  const fs::path png_path = dir / (figure.name + ".png");
  const fs::path json_path = dir / (figure.name + ".json");
  const fs::path png_tmp = temporary_for(png_path), json_tmp = temporary_for(json_path);
  bool json_in_place = false;
  try {
    write_bytes(png_tmp, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    write_bytes(json_tmp, numbers);
    fs::rename(json_tmp, json_path);
    json_in_place = true;
    fs::rename(png_tmp, png_path);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(png_tmp, ignored);
    fs::remove(json_tmp, ignored);
    if (json_in_place) fs::remove(json_path, ignored);  // no numbers without their picture
    throw std::runtime_error("writing " + figure.name + " into " + dir.string() + ": " + e.what());
  }
  return png_path;
}

FigureWriterQueue::FigureWriterQueue(fs::path dir, std::size_t in_flight,
                                     std::function<void(const fs::path&)> written)
    : dir_(std::move(dir)), in_flight_(std::max<std::size_t>(in_flight, 1)),
      written_(std::move(written)) {}

FigureWriterQueue::~FigureWriterQueue() {
  for (auto& f : pending_) {
    if (f.valid()) f.wait();
  }
}

void FigureWriterQueue::collect_oldest() {
  std::future<fs::path> oldest = std::move(pending_.front());
  pending_.pop_front();
  try {
    const fs::path path = oldest.get();
    if (written_) written_(path);
  } catch (...) {
    for (auto& f : pending_) f.wait();  // let the writes already started end first
    pending_.clear();
    throw;
  }
}

void FigureWriterQueue::submit(const Figure& figure, render::Image image) {
  while (pending_.size() >= in_flight_) collect_oldest();
  pending_.push_back(std::async(std::launch::async,
                                [dir = dir_, &figure, image = std::move(image)] {
                                  return write_figure(dir, figure, image);
                                }));
}

void FigureWriterQueue::finish() {
  while (!pending_.empty()) collect_oldest();
}

}  // namespace riemlab::figures
