// Writes a figure as DIR/NAME.png and DIR/NAME.json (the numbers the picture shows). Both files
// are first written completely under temporary names beside their final ones and then renamed, so
// a file under a final name is always complete: an interrupted or failed run leaves no
// half-written NAME.png or NAME.json behind (temporary files are removed on failure).
#pragma once

#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <string>

#include "app/figures/figure.hpp"
#include "render/image.hpp"

namespace riemlab::figures {

// Creates `dir` if needed and checks that files can be created in it. Throws std::runtime_error
// naming the folder and the reason.
void prepare_output_dir(const std::filesystem::path& dir);

// Returns the PNG's path. Throws std::runtime_error naming the file on failure.
std::filesystem::path write_figure(const std::filesystem::path& dir, const Figure& figure,
                                   const render::Image& image);

// write_figure on worker threads, so that PNG encoding (the slowest part of a figure) overlaps
// with drawing the next one on the GL thread. At most `in_flight` figures are being written at
// once (submit waits for the oldest beyond that: memory stays bounded for large pictures).
// Completions are reported in submission order, through `written` on the submitting thread; the
// files are exactly those write_figure writes. The first failure is rethrown by submit() or
// finish() once every write already started has ended.
class FigureWriterQueue {
 public:
  FigureWriterQueue(std::filesystem::path dir, std::size_t in_flight,
                    std::function<void(const std::filesystem::path&)> written);
  ~FigureWriterQueue();  // waits for the writes in flight (their errors are dropped)
  FigureWriterQueue(const FigureWriterQueue&) = delete;
  FigureWriterQueue& operator=(const FigureWriterQueue&) = delete;

  // `figure` must outlive the queue's work on it (until finish() or the next submits return).
  void submit(const Figure& figure, render::Image image);
  void finish();  // waits for every write

 private:
  void collect_oldest();

  std::filesystem::path dir_;
  std::size_t in_flight_;
  std::function<void(const std::filesystem::path&)> written_;
  std::deque<std::future<std::filesystem::path>> pending_;
};

}  // namespace riemlab::figures
