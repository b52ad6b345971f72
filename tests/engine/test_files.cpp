// Tests of engine/io's file handling: inputs capped and checked before reading (input_file.hpp),
// outputs checked and written without clobbering anything (output_file.hpp), and where the
// assets are found (assets.hpp).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/io/file_error.hpp"
#include "engine/io/assets.hpp"
#include "engine/io/input_file.hpp"
#include "engine/io/output_file.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/temp_dir.hpp"

using riemlab::FileError;
namespace io = riemlab::io;
namespace fs = std::filesystem;

namespace {

// The message of the FileError f throws.
template <class F>
std::string error_of(F f) {
  return riemlab::test::error_of<FileError>(f);
}

struct TempDir : riemlab::test::TempDir {
  TempDir() : riemlab::test::TempDir("files") {}
};

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string read(const std::string& path) { return io::read_input_file(path, 1 << 20); }

const std::string kNotRegular = ", not a regular file, and riemlab replaces only regular files";

}  // namespace

TEST_CASE("inputs: a regular file within its limit, read whole", "[files]") {
  const TempDir dir;
  write(dir.file("a.txt"), "hello\n");
  CHECK(read(dir.file("a.txt")) == "hello\n");
  CHECK(io::read_input_file(dir.file("a.txt"), 6) == "hello\n");  // exactly at the limit
  write(dir.file("empty.txt"), "");
  CHECK(read(dir.file("empty.txt")).empty());
  // A regular file whose size is not known in advance (0 in fstat) is read to its end.
  CHECK(read("/proc/self/status").find("Name:") != std::string::npos);
  CHECK(error_of([] { io::read_input_file("/proc/self/status", 10, "a status"); }) ==
        "cannot read /proc/self/status: it has more than the 10 bytes allowed for a status");
}

TEST_CASE("inputs: refused before reading, with the reason", "[files]") {
  const TempDir dir;
  write(dir.file("big.json"), std::string(2048, ' '));
  CHECK(error_of([&] { io::read_input_file(dir.file("big.json"), 1024, "a JSON file"); }) ==
        "cannot read " + dir.file("big.json") +
            ": it has 2048 bytes, more than the 1 KiB allowed for a JSON file");
  CHECK(error_of([&] { read(dir.file("missing")); }) ==
        "cannot read " + dir.file("missing") + ": " + std::strerror(ENOENT));
  CHECK(error_of([&] { read(dir.path.string()); }) ==
        "cannot read " + dir.path.string() + ": it is a directory, not a regular file");
  // A device would be read for ever; a FIFO would block until a writer comes.
  CHECK(error_of([] { read("/dev/zero"); }) ==
        "cannot read /dev/zero: it is a character device, not a regular file");
  REQUIRE(::mkfifo(dir.file("fifo").c_str(), 0600) == 0);
  CHECK(error_of([&] { read(dir.file("fifo")); }) ==
        "cannot read " + dir.file("fifo") + ": it is a FIFO (named pipe), not a regular file");
}

TEST_CASE("describe_size", "[files]") {
  CHECK(io::describe_size(16u << 20) == "16 MiB");
  CHECK(io::describe_size(512u << 10) == "512 KiB");
  CHECK(io::describe_size(1000) == "1000 bytes");
  CHECK(io::describe_size((1u << 20) + 1) == "1048577 bytes");
}

TEST_CASE("outputs: what may be written and what may not", "[files]") {
  const TempDir dir;
  CHECK_NOTHROW(io::check_output(dir.file("new.png")));
  write(dir.file("old.png"), "old");
  CHECK_NOTHROW(io::check_output(dir.file("old.png")));

  CHECK(error_of([&] { io::check_output(dir.file("no/such/out.png")); }) ==
        "cannot write " + dir.file("no/such/out.png") + ": " + std::strerror(ENOENT));
  CHECK(error_of([&] { io::check_output(dir.file("old.png") + "/x.png"); }) ==
        "cannot write " + dir.file("old.png") + "/x.png: " + std::strerror(ENOTDIR));
  CHECK(error_of([&] { io::check_output(dir.path.string()); }) ==
        "cannot write " + dir.path.string() + ": it is a directory" + kNotRegular);
  CHECK(error_of([] { io::check_output("/dev/null"); }) ==
        "cannot write /dev/null: it is a character device" + kNotRegular);
  REQUIRE(::mkfifo(dir.file("fifo").c_str(), 0600) == 0);
  CHECK(error_of([&] { io::check_output(dir.file("fifo")); }) ==
        "cannot write " + dir.file("fifo") + ": it is a FIFO (named pipe)" + kNotRegular);
  fs::create_symlink(dir.file("old.png"), dir.file("link.png"));
  CHECK(error_of([&] { io::check_output(dir.file("link.png")); }) ==
        "cannot write " + dir.file("link.png") + ": it is a symbolic link" + kNotRegular);
  CHECK(error_of([] { io::check_output(""); }) == "cannot write an output with an empty name");
  if (::geteuid() != 0) {  // root may write anywhere
    fs::create_directories(dir.path / "locked");
    fs::permissions(dir.path / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    CHECK(error_of([&] { io::check_output(dir.file("locked/x.png")); }) ==
          "cannot write " + dir.file("locked/x.png") + ": " + std::strerror(EACCES));
    fs::permissions(dir.path / "locked", fs::perms::owner_all);
  }
}

TEST_CASE("outputs: never an input, never twice", "[files]") {
  const TempDir dir;
  write(dir.file("in.json"), "{}");
  const std::vector<io::NamedFile> inputs = {{dir.file("in.json"), "the scene file"}};
  const std::string clash = "cannot write " + dir.file("in.json") + ": it is the scene file (" +
                            dir.file("in.json") + "), which this command reads; choose another name for -o";
  CHECK(error_of([&] { io::check_outputs({{dir.file("in.json"), "-o"}}, inputs); }) == clash);
  // The same file under another name: another spelling, a hard link.
  const std::string spelled = (dir.path / "." / "in.json").string();
  CHECK(error_of([&] { io::check_outputs({{spelled, "-o"}}, inputs); }).find("it is the scene file") !=
        std::string::npos);
  fs::create_hard_link(dir.file("in.json"), dir.file("hard.json"));
  CHECK(error_of([&] { io::check_outputs({{dir.file("hard.json"), "-o"}}, inputs); })
            .find("it is the scene file") != std::string::npos);
  // Two outputs with one name, before either exists.
  CHECK(error_of([&] {
          io::check_outputs({{dir.file("a.json"), "--state"},
                             {(dir.path / "." / "a.json").string(), "--save-scene"}});
        }) == "cannot write " + (dir.path / "." / "a.json").string() +
                  ": it is given for both --state and --save-scene; each output needs its own name");
  CHECK_NOTHROW(io::check_outputs({{dir.file("out.png"), "-o"}, {dir.file("out.json"), "--out"}}, inputs));
  CHECK(read(dir.file("in.json")) == "{}");
}

TEST_CASE("outputs: written whole under a unique temporary name, then renamed", "[files]") {
  const TempDir dir;
  const std::string path = dir.file("out.txt");
  {
    // Two writers of one name at once do not share a temporary file; the last rename wins.
    io::OutputFile first(path), second(path);
    first.write("first");
    second.write("second");
    CHECK(dir.entries() == 2);  // two temporary files, no out.txt yet
    CHECK(!fs::exists(path));
    first.commit();
    CHECK(read(path) == "first");
    second.commit();
  }
  CHECK(read(path) == "second");
  CHECK(dir.entries() == 1);

  // Not committed: the temporary file goes, the old file stays.
  {
    io::OutputFile abandoned(path);
    abandoned.write("half");
  }
  CHECK(read(path) == "second");
  CHECK(dir.entries() == 1);

  // A replaced file keeps its permissions; a new one gets 0666 less the umask.
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  io::write_file_atomically(path, "third");
  CHECK(fs::status(path).permissions() ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
  const mode_t mask = ::umask(022);
  io::write_file_atomically(dir.file("new.txt"), "x");
  ::umask(mask);
  CHECK(fs::status(dir.file("new.txt")).permissions() ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read));

  // A symbolic link given as output is refused, not replaced by a file.
  fs::create_symlink(path, dir.file("link.txt"));
  CHECK_THROWS_AS(io::write_file_atomically(dir.file("link.txt"), "x"), FileError);
  CHECK(fs::is_symlink(dir.file("link.txt")));
  CHECK(read(path) == "third");
}

TEST_CASE("outputs: a write that fails (a full disk, a size limit) names the output", "[files]") {
  // RLIMIT_FSIZE makes write() fail with EFBIG past a few bytes, as a full disk fails with ENOSPC:
  // the same path through OutputFile. SIGXFSZ, which would end the process, is ignored meanwhile.
  const TempDir dir;
  const std::string path = dir.file("out.txt");
  write(path, "old contents");
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  REQUIRE(::sigaction(SIGXFSZ, &ignore, &previous) == 0);
  rlimit limit{}, saved{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
  limit = saved;
  limit.rlim_cur = 100;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &limit) == 0);
  const std::string message = error_of([&] { io::write_file_atomically(path, std::string(1000, 'x')); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::sigaction(SIGXFSZ, &previous, nullptr);
  CHECK(message == "cannot write " + path + ": " + std::strerror(EFBIG));
  CHECK(read(path) == "old contents");
  CHECK(dir.entries() == 1);  // the temporary file is gone
}

TEST_CASE("assets: found from the program, or where RIEMLAB_ASSETS says", "[files][assets]") {
  // This test binary is in build/tests/engine/: the checkout's assets are three folders up.
  const auto found = io::find_assets_dir();
  REQUIRE(found);
  CHECK(fs::exists(*found / "figures" / "fig3a.json"));
  CHECK(fs::exists(*found / "bimanual" / "pouring.csv"));
  CHECK(io::describe_asset_search().find("found: " + found->string()) != std::string::npos);

  const TempDir dir;
  fs::create_directories(dir.path / "assets" / "figures");
  fs::create_directories(dir.path / "assets" / "bimanual");
  ::setenv("RIEMLAB_ASSETS", (dir.path / "assets").c_str(), 1);
  CHECK(io::assets_dir() == dir.path / "assets");
  CHECK(io::describe_asset_search().find("$RIEMLAB_ASSETS (" + (dir.path / "assets").string()) !=
        std::string::npos);
  ::setenv("RIEMLAB_ASSETS", dir.path.c_str(), 1);  // no figures/ there: the next place is used
  CHECK(io::assets_dir() == *found);
  ::unsetenv("RIEMLAB_ASSETS");
}
