// `riemlab figures` on bad input: an unknown figure name, an output folder that cannot be
// written, a malformed scene file. Each gives a clear message and a non-zero exit, and leaves no
// file under a final name (NAME.png, NAME.json) that looks finished. The binary is run as a
// separate process (its path comes from the build: RIEMLAB_BINARY).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/figures/figure_config.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riemlab_figures_cli_" + name + "_" +
                                                    std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Run run(const std::string& arguments, const fs::path& dir) {
  const std::string command = std::string(RIEMLAB_BINARY) + " figures " + arguments + " >" +
                              (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

// Files in `dir` other than the captured stdout/stderr.
std::vector<std::string> written(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != "stdout" && n != "stderr") names.push_back(n);
  }
  return names;
}

}  // namespace

TEST_CASE("figures: a good run writes NAME.png and NAME.json and nothing else", "[figures][cli]") {
  const fs::path dir = scratch("good");
  const Run r = run("--only fig1b --size 96x96 --out " + (dir / "out").string(), dir);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  std::vector<std::string> files = written(dir / "out");
  std::sort(files.begin(), files.end());
  CHECK(files == std::vector<std::string>{"fig1b.json", "fig1b.png"});
  CHECK(r.out.find("fig1b.png") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("figures: an unknown figure name", "[figures][cli]") {
  const fs::path dir = scratch("unknown");
  const Run r = run("--only fig1a fig42 --out " + (dir / "out").string(), dir);
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("unknown figure 'fig42'") != std::string::npos);
  CHECK(r.err.find("fig1a") != std::string::npos);  // the known names are listed
  CHECK(written(dir / "out").empty());
  fs::remove_all(dir);
}

TEST_CASE("figures: an output folder that cannot be written", "[figures][cli]") {
  const fs::path dir = scratch("unwritable");
  SECTION("a folder that cannot be created") {
    const Run r = run("--only fig1b --size 64x64 --out /proc/forbidden/figures", dir);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("/proc/forbidden/figures") != std::string::npos);
  }
  SECTION("a path that is a file") {
    std::ofstream(dir / "a_file") << "not a folder";
    const Run r = run("--only fig1b --size 64x64 --out " + (dir / "a_file").string(), dir);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("is not a folder") != std::string::npos);
    CHECK(slurp(dir / "a_file") == "not a folder");
  }
  SECTION("a final name that cannot be replaced: no half-written pair is left") {
    fs::create_directories(dir / "out" / "fig1b.png");  // a folder where the PNG should go
    const Run r = run("--only fig1b --size 64x64 --out " + (dir / "out").string(), dir);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("fig1b") != std::string::npos);
    CHECK(written(dir / "out") == std::vector<std::string>{"fig1b.png"});  // only the folder
    CHECK(fs::is_directory(dir / "out" / "fig1b.png"));
  }
  fs::remove_all(dir);
}

TEST_CASE("figures: a malformed scene file", "[figures][cli]") {
  const fs::path dir = scratch("malformed");
  const fs::path scenes = dir / "scenes";
  fs::create_directories(scenes);
  for (const auto& e : fs::directory_iterator(riemlab::figures::default_figure_dir()))
    fs::copy_file(e.path(), scenes / e.path().filename());
  const std::string args = "--only fig1b fig3a --size 64x64 --scenes " + scenes.string() +
                           " --out " + (dir / "out").string();

  SECTION("not JSON") {
    std::ofstream(scenes / "fig3a.json") << "{\"kind\": \"figure\",\n \"figure\": \"fig3a\",, }";
    const Run r = run(args, dir);
    CHECK(r.exit_code != 0);
    // file:line:column of the error
    CHECK(r.err.find((scenes / "fig3a.json").string() + ":2:") != std::string::npos);
  }
  SECTION("a covariance that is not positive definite") {
    std::string text = slurp(scenes / "fig3a.json");
    const std::string from = "[[0.12, 0.04], [0.04, 0.06]]";
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "[[0.12, 0.5], [0.5, 0.06]]");
    std::ofstream(scenes / "fig3a.json") << text;
    const Run r = run(args, dir);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("fig3a.json") != std::string::npos);
    CHECK(r.err.find("gaussians[0].covariance") != std::string::npos);
    CHECK(r.err.find("not positive definite") != std::string::npos);
  }
  SECTION("a missing parameter") {
    std::ofstream(scenes / "fig3a.json") << R"({"kind": "figure", "figure": "fig3a", "parameters": {}})";
    const Run r = run(args, dir);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("missing key 'gaussians'") != std::string::npos);
  }
  SECTION("a scene file of another figure") {
    fs::copy_file(scenes / "fig1b.json", scenes / "fig3a.json", fs::copy_options::overwrite_existing);
    const Run r = run(args, dir);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("expected 'fig3a'") != std::string::npos);
  }
  // Every configuration is checked before anything is drawn: not even the good fig1b is written.
  CHECK(written(dir / "out").empty());
  fs::remove_all(dir);
}

TEST_CASE("figures: bad arguments", "[figures][cli]") {
  const fs::path dir = scratch("arguments");
  CHECK(run("--size 10x", dir).exit_code == 2);
  CHECK(run("--size 10x", dir).err.find("--size expects WxH") != std::string::npos);
  CHECK(run("--bogus", dir).err.find("unknown argument '--bogus'") != std::string::npos);
  CHECK(run("--only", dir).exit_code == 2);
  fs::remove_all(dir);
}
