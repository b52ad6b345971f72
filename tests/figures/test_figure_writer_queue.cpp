// Figures written on worker threads (figure_writer.hpp, FigureWriterQueue): the files are those
// write_figure writes, reported in submission order; nothing is written until the caller allows
// it, and nothing at all when it refuses (a figure that could not be built).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/figures/figure_writer.hpp"

using namespace riemlab;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riemlab_writer_queue_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// "f<k>" (+= rather than "f" + ...: GCC 12 warns falsely about the latter, -Wrestrict).
std::string name_of(int k) {
  std::string name = "f";
  name += std::to_string(k);
  return name;
}

figures::Figure figure(int k) {
  figures::Figure f;
  f.name = name_of(k);
  f.numbers = json::Value::Object{};
  f.numbers.set("k", static_cast<double>(k));
  return f;
}

render::Image picture(int k) {
  render::Image image{16, 8, std::vector<std::uint8_t>(16 * 8 * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<std::uint8_t>(i * (k + 1));
  return image;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("the writer queue writes what write_figure writes, in order", "[figures][writer]") {
  const fs::path dir = fresh_dir("order"), reference = fresh_dir("reference");
  std::vector<figures::Figure> figs;
  for (int k = 0; k < 7; ++k) figs.push_back(figure(k));
  std::promise<void> may_write;
  std::vector<std::string> reported;
  {
    figures::FigureWriterQueue queue(dir, 2, may_write.get_future().share(),
                                     [&](const fs::path& p) { reported.push_back(p.filename().string()); });
    for (int k = 0; k < 7; ++k) queue.submit(figs[static_cast<std::size_t>(k)], picture(k));
    CHECK(fs::is_empty(dir));  // not yet allowed
    may_write.set_value();
    queue.finish();
  }
  REQUIRE(reported.size() == 7);
  for (int k = 0; k < 7; ++k) {
    CHECK(reported[static_cast<std::size_t>(k)] == name_of(k) + ".png");
    const fs::path expected = figures::write_figure(reference, figs[static_cast<std::size_t>(k)], picture(k));
    CHECK(bytes_of(dir / expected.filename()) == bytes_of(expected));
    const std::string json = name_of(k) + ".json";
    CHECK(bytes_of(dir / json) == bytes_of(reference / json));
  }
}

TEST_CASE("a refused writer queue writes nothing and says why", "[figures][writer]") {
  const fs::path dir = fresh_dir("refused");
  const figures::Figure a = figure(1), b = figure(2), c = figure(3);
  std::promise<void> may_write;
  figures::FigureWriterQueue queue(dir, 1, may_write.get_future().share(), nullptr);
  queue.submit(a, picture(1));
  queue.submit(b, picture(2));
  queue.submit(c, picture(3));
  may_write.set_exception(std::make_exception_ptr(std::runtime_error("fig9: bad parameters")));
  CHECK_THROWS_WITH(queue.finish(), Catch::Contains("fig9: bad parameters"));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("a write that fails is reported with its file, the others still written", "[figures][writer]") {
  const fs::path dir = fresh_dir("failing");
  const figures::Figure good = figure(1);
  figures::Figure bad = figure(2);
  bad.name = "no_such_folder/f2";  // its files cannot be created
  std::promise<void> may_write;
  may_write.set_value();
  std::vector<std::string> reported;
  figures::FigureWriterQueue queue(dir, 2, may_write.get_future().share(),
                                   [&](const fs::path& p) { reported.push_back(p.filename().string()); });
  queue.submit(bad, picture(2));
  queue.submit(good, picture(1));
  CHECK_THROWS_WITH(queue.finish(), Catch::Contains("f2"));
  CHECK(reported == std::vector<std::string>{"f1.png"});
  CHECK(fs::exists(dir / "f1.png"));
}
