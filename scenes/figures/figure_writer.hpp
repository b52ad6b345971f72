// Writes a figure as DIR/NAME.png and DIR/NAME.json (the numbers the picture shows). Both files
// are first written completely under unique temporary names beside their final ones and then
// renamed (io::OutputFile, engine/io/output_file.hpp), so a file under a final name is always
// complete: an interrupted or failed run leaves no half-written NAME.png or NAME.json behind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <condition_variable>
#include <future>
#include <mutex>
#include <string>
#include <vector>

#include "scenes/figures/figure.hpp"
#include "render/image.hpp"

namespace riemlab::figures {

// Creates `dir` if needed and checks that files can be created in it. Throws std::runtime_error
// naming the folder and the reason.
void prepare_output_dir(const std::filesystem::path& dir);

// Returns the PNG's path. Throws FileError naming the file and the reason on failure.
std::filesystem::path write_figure(const std::filesystem::path& dir, const Figure& figure,
                                   const render::Image& image);
// The same with the picture already encoded (render::encode_png).
std::filesystem::path write_encoded_figure(const std::filesystem::path& dir, const Figure& figure,
                                           const std::vector<std::uint8_t>& png);

// write_figure on worker threads, so that PNG encoding (the slowest part of a figure) overlaps
// with drawing the next one on the GL thread. Each job encodes at once, keeps only the PNG's bytes,
// then waits for `may_write` before writing anything: the caller sets it when writing may start
// (every figure built, the folder ready), or sets an exception to have the jobs write nothing. At
// most `encoding` pictures are being encoded at once (submit waits beyond that: memory stays
// bounded for large pictures). Completions are reported in submission order, through `written` on
// the thread calling finish(); the files are exactly those write_figure writes. The first failure
// is rethrown by finish() once every job has ended.
class FigureWriterQueue {
 public:
  FigureWriterQueue(std::filesystem::path dir, std::size_t encoding,
                    std::shared_future<void> may_write,
                    std::function<void(const std::filesystem::path&)> written);
  ~FigureWriterQueue();  // waits for the jobs in flight (their errors are dropped)
  FigureWriterQueue(const FigureWriterQueue&) = delete;
  FigureWriterQueue& operator=(const FigureWriterQueue&) = delete;

  // `figure` must outlive the queue's work on it (until finish() or the destructor returns).
  void submit(const Figure& figure, render::Image image);
  void finish();  // waits for every job, reports them in order, rethrows the first failure

 private:
  std::filesystem::path dir_;
  std::size_t encoding_limit_;
  std::shared_future<void> may_write_;
  std::function<void(const std::filesystem::path&)> written_;
  std::mutex mutex_;
  std::condition_variable encoded_;
  std::size_t encoding_ = 0;  // jobs still encoding
  std::deque<std::future<std::filesystem::path>> pending_;
};

// Writes DIR/NAME.svg the same way (complete or not at all). Returns its path.
std::filesystem::path write_svg(const std::filesystem::path& dir, const std::string& name,
                                const std::string& svg);

}  // namespace riemlab::figures
