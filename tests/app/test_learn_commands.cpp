// riemlab demo-data, fit and reproduce run as a user runs them, on the bundled reach data: the
// defaults give the bundled files byte for byte, a fit writes a model the engine reads back and
// reports its held-out error, a reproduction is written as CSV or JSON, and every mistake is an
// exit code and a message naming it.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "engine/learn/model_file.hpp"
#include "tests/support/process.hpp"

namespace {

namespace fs = std::filesystem;
using riemlab::test::ProcessRun;
using riemlab::test::read_text;

const fs::path kAssets = fs::path(RIEMLAB_SOURCE_DIR) / "assets" / "demos";

struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("riemlab_learn_" + std::to_string(::getpid()) + "_" +
                                       std::to_string(counter()++));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  static int& counter() {
    static int c = 0;
    return c;
  }
};

ProcessRun run_in(const fs::path& dir, const std::string& arguments) {
  std::string command = "cd '";
  command += dir.string();
  command += "' && ";
  command += RIEMLAB_BINARY;
  command += ' ';
  command += arguments;
  return riemlab::test::run_process(command);
}

std::string bundled(const char* name) { return "'" + (kAssets / name).string() + "'"; }

TEST_CASE("demo-data, defaults: the bundled reach data byte for byte", "[app][learn]") {
  Scratch s;
  const ProcessRun r = run_in(s.dir, "demo-data");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(read_text(s.dir / "reach.csv") == read_text(kAssets / "reach.csv"));
  CHECK(read_text(s.dir / "reach_frames.json") == read_text(kAssets / "reach_frames.json"));
}

TEST_CASE("fit, then reproduce: a TP-GMM of the reach data, its held-out error, its output",
          "[app][learn]") {
  Scratch s;
  const ProcessRun fit = run_in(s.dir, "fit " + bundled("reach.csv") + " --components 2:4 --frames " +
                                           bundled("reach_frames.json") +
                                           " --regularization min-eigenvalue:0.001 --hold-out d8"
                                           " -o tp.json");
  INFO(fit.out << fit.err);
  REQUIRE(fit.exit_code == 0);
  CHECK(fit.out.find("8 demonstrations, 800 samples on R1xR3xS3") != std::string::npos);
  CHECK(fit.out.find("sign flips made continuous") != std::string::npos);
  CHECK(fit.out.find("<- kept") != std::string::npos);
  CHECK(fit.out.find("held out:\n  d8 (100 samples):  R3 (factor 1) rms") != std::string::npos);
  CHECK(fit.err.find("K = 2, EM step 0: average log-likelihood") != std::string::npos);
  const riemlab::learn::Model model = riemlab::learn::read_model((s.dir / "tp.json").string());
  CHECK(model.task_parameterized);
  CHECK(model.frames.size() == 2);
  CHECK(model.info.demonstrations == 7);
  CHECK(model.info.command.find("riemlab fit ") == 0);

  // The held-out demonstration's frames, as a new situation.
  const ProcessRun frames = run_in(s.dir, "demo-data --out all.csv --frames all_frames.json");
  REQUIRE(frames.exit_code == 0);
  const ProcessRun tp_without = run_in(s.dir, "reproduce tp.json --at 0:1:11 -o out.csv");
  CHECK(tp_without.exit_code == 1);
  CHECK(tp_without.err.find("give the new situation's frames (--frames NEW.json)") !=
        std::string::npos);

  const ProcessRun gmm = run_in(s.dir, "fit " + bundled("reach.csv") +
                                           " --components 3 --quiet -o gmm.json");
  REQUIRE(gmm.exit_code == 0);
  CHECK(gmm.err.empty());
  const ProcessRun csv = run_in(s.dir, "reproduce gmm.json --at 0:1:11 -o out.csv");
  INFO(csv.err);
  REQUIRE(csv.exit_code == 0);
  const std::string text = read_text(s.dir / "out.csv");
  CHECK(text.find("in_0,mean_0,mean_1,mean_2,mean_3,mean_4,mean_5,mean_6,cov_0_0,") == 0);
  CHECK(std::count(text.begin(), text.end(), '\n') == 12);
  const ProcessRun json = run_in(s.dir, "reproduce gmm.json --at 0,0.5 -o out.json");
  REQUIRE(json.exit_code == 0);
  CHECK(read_text(s.dir / "out.json").find("\"output\": \"R3xS3\"") != std::string::npos);
}

TEST_CASE("fit and reproduce: mistakes are exit code 2, bad data exit code 1, inputs never "
          "replaced", "[app][learn]") {
  Scratch s;
  const auto check = [&](const std::string& args, int code, const std::string& message) {
    const ProcessRun r = run_in(s.dir, args);
    INFO("riemlab " << args << "\n" << r.err);
    CHECK(r.exit_code == code);
    CHECK(r.err.find(message) != std::string::npos);
  };
  const std::string data = bundled("reach.csv");
  check("fit " + data + " -o m.json", 2, "no --components given");
  check("fit " + data + " --components 0 -o m.json", 2, "--components: expected an integer in [1, 1000]");
  check("fit " + data + " --components 5:3 -o m.json", 2, "--components");
  check("fit " + data + " --components 3 --regularization 0.1 -o m.json", 2,
        "--regularization: expected shrinkage:L, min-eigenvalue:L or none");
  check("fit " + data + " --components 3 --init random -o m.json", 2, "--init: expected time or kmeans++");
  check("fit " + data + " --components 3 --manifold R1xQ3 -o m.json", 2, "unknown factor 'Q3'");
  check("fit " + data + " --components 3 --manifold R1xR3 -o m.json", 1, "R1xR3xS3");
  check("fit " + data + " --components 3 --hold-out nobody -o m.json", 1,
        "--hold-out: there is no demonstration 'nobody'");
  check("fit " + data + " --components 3 -o " + data, 1, "which this command reads");
  check("fit nowhere.csv --components 3 -o m.json", 1, "nowhere.csv");
  check("reproduce nowhere.json --at 0 -o o.csv", 1, "nowhere.json");
  check("reproduce m.json -o o.csv", 2, "one of --at VALUES and --at-csv FILE");
  check("reproduce m.json --at 0 -o o.txt", 2, "must end in .csv or .json");
  check("reproduce m.json --at 0,x -o o.csv", 2, "--at: expected a number");
  check("reproduce " + bundled("reach.csv") + " --at 0 -o o.csv", 1, "reach.csv");
}

}  // namespace
