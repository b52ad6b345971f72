#include "app/figures/figure_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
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
  return write_encoded_figure(dir, figure, render::encode_png(image));
}

fs::path write_encoded_figure(const fs::path& dir, const Figure& figure,
                              const std::vector<std::uint8_t>& png) {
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

FigureWriterQueue::FigureWriterQueue(fs::path dir, std::size_t encoding,
                                     std::shared_future<void> may_write,
                                     std::function<void(const fs::path&)> written)
    : dir_(std::move(dir)), encoding_limit_(std::max<std::size_t>(encoding, 1)),
      may_write_(std::move(may_write)), written_(std::move(written)) {}

FigureWriterQueue::~FigureWriterQueue() {
  for (auto& f : pending_) {
    if (f.valid()) f.wait();
  }
}

void FigureWriterQueue::submit(const Figure& figure, render::Image image) {
  {
    std::unique_lock lock(mutex_);
    encoded_.wait(lock, [&] { return encoding_ < encoding_limit_; });
    ++encoding_;
  }
  pending_.push_back(std::async(std::launch::async, [this, &figure, image = std::move(image)]() mutable {
    std::vector<std::uint8_t> png;
    try {
      png = render::encode_png(image);
    } catch (...) {
      const std::lock_guard lock(mutex_);
      --encoding_;
      encoded_.notify_one();
      throw;
    }
    image = render::Image{};  // only the PNG's bytes wait
    {
      const std::lock_guard lock(mutex_);
      --encoding_;
      encoded_.notify_one();
    }
    may_write_.get();  // rethrows the caller's reason not to write
    return write_encoded_figure(dir_, figure, png);
  }));
}

void FigureWriterQueue::finish() {
  std::exception_ptr first;
  while (!pending_.empty()) {
    std::future<fs::path> oldest = std::move(pending_.front());
    pending_.pop_front();
    try {
      const fs::path path = oldest.get();
      if (written_) written_(path);
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace riemlab::figures
