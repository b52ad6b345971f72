// The `riemlab` binary never clobbers a file: an output that is an input, a link, a FIFO or a
// folder is refused before any work, with a message naming it and why, and the file is left as it
// was; a write that fails names the output and the reason. Inputs that are not regular files or
// are too large are refused at once, before anything is read.
#include <sys/stat.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/process.hpp"
#include "tests/support/reference.hpp"

namespace fs = std::filesystem;
using riemlab::test::ProcessRun;
using riemlab::test::read_text;

namespace {

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("riemlab_output_files_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(riemlab::test::source_path("assets/scenes/product_of_three.json"), dir / "in.json");
  }
  ~Scratch() { fs::remove_all(dir); }
};

// `riemlab ARGS` in `dir`, given at most 60 s (a FIFO that blocked would otherwise hang the test).
ProcessRun run_in(const fs::path& dir, const std::string& arguments, const std::string& prefix = "") {
  return riemlab::test::run_process("cd '" + dir.string() + "' && " + prefix + "timeout 60 '" +
                                    RIEMLAB_BINARY + "' " + arguments);
}

// Checks a refusal: exit 1, the message on stderr, nothing new in the folder.
void check_refused(const fs::path& dir, const std::string& arguments, const std::string& message) {
  INFO("riemlab " << arguments);
  std::size_t before = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++before;
  const ProcessRun r = run_in(dir, arguments);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(message) != std::string::npos);
  std::size_t after = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++after;
  CHECK(after == before);
}

const std::string kNotRegular = ", not a regular file, and riemlab replaces only regular files";

}  // namespace

TEST_CASE("render: an output that is the input, a link, a FIFO or a folder", "[app][files]") {
  const Scratch s;
  const std::string original = read_text(s.dir / "in.json");
  check_refused(s.dir, "render in.json -o in.json",
                "riemlab render: error: cannot write in.json: it is the scene file (in.json), which "
                "this command reads; choose another name for -o");
  check_refused(s.dir, "render in.json -o ./in.json", "it is the scene file");
  CHECK(read_text(s.dir / "in.json") == original);

  std::ofstream(s.dir / "target.png") << "keep me";
  fs::create_symlink(s.dir / "target.png", s.dir / "link.png");
  check_refused(s.dir, "render in.json -o link.png", "cannot write link.png: it is a symbolic link" + kNotRegular);
  CHECK(fs::is_symlink(s.dir / "link.png"));
  CHECK(read_text(s.dir / "target.png") == "keep me");

  REQUIRE(::mkfifo((s.dir / "pipe").c_str(), 0600) == 0);
  check_refused(s.dir, "render in.json -o pipe", "cannot write pipe: it is a FIFO (named pipe)" + kNotRegular);
  fs::create_directories(s.dir / "folder.png");
  check_refused(s.dir, "render in.json -o folder.png", "cannot write folder.png: it is a directory" + kNotRegular);
  check_refused(s.dir, "render in.json -o /nonexistent/dir/out.png",
                "cannot write /nonexistent/dir/out.png: No such file or directory");
}

TEST_CASE("render: a device, a FIFO or a huge file as the scene is refused at once", "[app][files]") {
  const Scratch s;
  check_refused(s.dir, "render /dev/zero -o out.png",
                "cannot read /dev/zero: it is a character device, not a regular file");
  REQUIRE(::mkfifo((s.dir / "pipe.json").c_str(), 0600) == 0);
  check_refused(s.dir, "render pipe.json -o out.png",
                "cannot read pipe.json: it is a FIFO (named pipe), not a regular file");
  fs::resize_file(s.dir / "in.json", 17u << 20);  // a sparse 17 MiB file
  check_refused(s.dir, "render in.json -o out.png",
                "cannot read in.json: it has 17825792 bytes, more than the 16 MiB allowed for a JSON file");
}

TEST_CASE("render: a write that fails halfway names the output and the reason", "[app][files]") {
  // A file size limit (ulimit -f, in 512-byte blocks) stands for a full disk: write() fails the
  // same way, with EFBIG instead of ENOSPC. SIGXFSZ is ignored so that the program sees the error.
  const Scratch s;
  std::ofstream(s.dir / "out.png") << "old picture";
  const ProcessRun r = run_in(s.dir, "render in.json -o out.png --size 256x256", "trap '' XFSZ; ulimit -f 2; ");
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("cannot write out.png: File too large") != std::string::npos);
  CHECK(read_text(s.dir / "out.png") == "old picture");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(s.dir)) ++files;
  CHECK(files == 2);  // in.json and out.png: no temporary file left
}

TEST_CASE("every command checks its outputs before doing any work", "[app][files]") {
  const Scratch s;
  fs::copy(riemlab::test::source_path("assets/figures"), s.dir / "figures");
  const std::string fig1b = read_text(s.dir / "figures" / "fig1b.json");
  check_refused(s.dir, "figures --only fig1b --scenes figures --out figures",
                "cannot write figures/fig1b.json: it is the configuration of fig1b (figures/fig1b.json)");
  CHECK(read_text(s.dir / "figures" / "fig1b.json") == fig1b);

  check_refused(s.dir, "crossval --out same.json --boxplot same.json",
                "cannot write same.json: it is given for both --out and --boxplot");
  check_refused(s.dir, "crossval --out missing/x.json", "cannot write missing/x.json: No such file or directory");
  check_refused(s.dir, "bimanual-data --out figures", "cannot write figures: it is a directory");
  // The GUI checks before it looks for a display or opens the scene.
  check_refused(s.dir, "gui --scene in.json --save-scene in.json", "cannot write in.json: it is the scene file");
  check_refused(s.dir, "gui --scene in.json --frames 3 --screenshot missing/view.png",
                "cannot write missing/view.png: No such file or directory");
  check_refused(s.dir, "gui --scene in.json --state a.json --record-events a.json",
                "cannot write a.json: it is given for both --state and --record-events");
}

TEST_CASE("bimanual-data never replaces the bundled data set unless told to", "[app][files]") {
  const Scratch s;
  const fs::path root = s.dir / "checkout";
  fs::create_directories(root / "build" / "app");
  fs::copy_file(RIEMLAB_BINARY, root / "build" / "app" / "riemlab");
  fs::copy(riemlab::test::source_path("assets"), root / "assets", fs::copy_options::recursive);
  const fs::path bundled = root / "assets" / "bimanual" / "pouring.csv";
  std::ofstream(bundled, std::ios::app) << "# edited\n";
  const std::string edited = read_text(bundled);
  const auto run = [&](const std::string& arguments) {
    return riemlab::test::run_process("cd '" + bundled.parent_path().string() + "' && '" +
                                      (root / "build" / "app" / "riemlab").string() + "' " + arguments);
  };
  const ProcessRun refused = run("bimanual-data");
  CHECK(refused.exit_code == 1);
  CHECK(refused.err.find("cannot write pouring.csv: it is the bundled data set; to replace it, give "
                         "--out pouring.csv explicitly") != std::string::npos);
  CHECK(read_text(bundled) == edited);
  const ProcessRun told = run("bimanual-data --out pouring.csv");
  CHECK(told.exit_code == 0);
  CHECK(read_text(bundled) == read_text(riemlab::test::source_path("assets/bimanual/pouring.csv")));
}
