#include "scenes/figures/figure_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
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
  return write_encoded_figure(dir, figure, render::encode_png(image));
}

fs::path write_encoded_figure(const fs::path& dir, const Figure& figure,
                              const std::vector<std::uint8_t>& png) {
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
