// riemlab show run as a user runs it (docs/commands.md, "riemlab show"): on the bundled reach data
// (R1xR3xS3) and on a small generated R1xR2xS2 set, the picture is drawn (not blank, one panel per
// factor besides the input), its numbers are the engine's reproduction, the reproduction's curve
// lands on the sphere where the panel's camera puts it, and every mistake is an exit code and a
// message naming the file or the value.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenes/camera_json.hpp"
#include "app/show/show_layout.hpp"
#include "engine/errors.hpp"
#include "engine/io/json.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/learn/reproduce.hpp"
#include "tests/support/picture.hpp"
#include "tests/support/process.hpp"

namespace {

using namespace riemlab;
namespace fs = std::filesystem;
using test::ProcessRun;

const fs::path kReach = fs::path(RIEMLAB_SOURCE_DIR) / "assets" / "demos" / "reach.csv";

struct Scratch {
  fs::path dir;
  Scratch() {
    static int counter = 0;
    std::string name = "riemlab_show_";
    name += std::to_string(::getpid());
    name += '_';
    name += std::to_string(counter++);
    dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string operator/(const std::string& file) const { return "'" + (dir / file).string() + "'"; }
};

ProcessRun riemlab_run(const std::string& arguments) {
  std::string command = RIEMLAB_BINARY;
  command += ' ';
  command += arguments;
  return test::run_process(command);
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Demonstrations on R1xR2xS2: a point of the plane and one of the sphere moving along a great
// circle from near +x towards +y, each demonstration offset a little, so that an S^2 panel and an
// R^2 chart are drawn.
void write_sphere_demos(const fs::path& path) {
  std::ofstream out(path);
  out << "# manifold: R1xR2xS2\ndemo,t,a,b,x,y,z\n";
  for (int d = 0; d < 5; ++d) {
    for (int i = 0; i < 60; ++i) {
      const double t = i / 59.0, angle = 1.2 * t + 0.03 * d, lift = 0.35 + 0.02 * d;
      const Eigen::Vector3d p = Eigen::Vector3d(std::cos(angle), std::sin(angle), lift).normalized();
      char row[200];
      std::snprintf(row, sizeof row, "d%d,%.6f,%.6f,%.6f,%.8f,%.8f,%.8f\n", d + 1, t, t + 0.05 * d, 1.0 - t * t,
                    p.x(), p.y(), p.z());
      out << row;
    }
  }
}

using test::Picture;
using test::read_png;

// The fraction of a rectangle's pixels that are not the white background.
double inked_fraction(const Picture& p, int x0, int y0, int x1, int y1) {
  std::size_t inked = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* c = p.at(x, y);
      inked += c[0] + c[1] + c[2] < 3 * 235;
    }
  return static_cast<double>(inked) / (static_cast<double>(x1 - x0) * (y1 - y0));
}

// An orange pixel (the reproduction, figures::palette::orange, shaded) within `radius` of (x, y).
bool orange_near(const Picture& p, double x, double y, int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = static_cast<int>(x) + dx, py = static_cast<int>(y) + dy;
      if (px < 0 || py < 0 || px >= p.width || py >= p.height) continue;
      const unsigned char* c = p.at(px, py);
      if (c[0] > 170 && c[1] > 60 && c[1] < 170 && c[2] < 90 && c[0] > c[1] + 50) return true;
    }
  return false;
}

double largest_gap(const json::Value& a, const Eigen::MatrixXd& b) {
  double gap = 0.0;
  for (Eigen::Index s = 0; s < b.cols(); ++s) {
    const std::vector<double> v = a.at(static_cast<std::size_t>(s))["mean"].numbers(static_cast<std::size_t>(b.rows()));
    for (Eigen::Index i = 0; i < b.rows(); ++i) gap = std::max(gap, std::abs(v[static_cast<std::size_t>(i)] - b(i, s)));
  }
  return gap;
}

}  // namespace

TEST_CASE("show on the reach data: two panels inked, the numbers are the reproduction file's", "[app][show]") {
  Scratch s;
  const ProcessRun fit = riemlab_run("fit " + quoted(kReach) + " --components 4 --quiet -o " + s / "gmm.json");
  INFO(fit.out << fit.err);
  REQUIRE(fit.exit_code == 0);
  const ProcessRun repro = riemlab_run("reproduce " + s / "gmm.json" + " --at 0:1:40 -o " + s / "repro.json");
  INFO(repro.out << repro.err);
  REQUIRE(repro.exit_code == 0);
  const ProcessRun show = riemlab_run("show " + s / "gmm.json" + " --data " + quoted(kReach) +
                                      " --reproduction " + s / "repro.json" + " -o " + s / "fig.png" + " --svg");
  INFO(show.out << show.err);
  REQUIRE(show.exit_code == 0);
  CHECK(show.out.find("2 panels") != std::string::npos);

  const json::Value n = json::parse_file((s.dir / "fig.json").string());
  const json::Value& layout = n["layout"];
  REQUIRE(layout["panels"].size() == 2);  // R3 and S3; R1 (t) is the charts' axis
  CHECK(layout["panels"].at(0)["kind"].string() == "chart");
  CHECK(layout["panels"].at(1)["kind"].string() == "orientation");
  CHECK(layout["panels"].at(1)["position_factor"].integer() == 1);
  CHECK(n["data"]["demonstrations"].number() == 8);

  // The numbers are the engine's GMR of the model at the same inputs.
  const learn::Model model = learn::read_model((s.dir / "gmm.json").string());
  Eigen::MatrixXd at(1, 40);
  for (int i = 0; i < 40; ++i) at(0, i) = i / 39.0;
  const int inputs[] = {0};
  const learn::Reproduction r = learn::reproduce(model, inputs, at, {});
  REQUIRE(n["reproduction"]["steps"].size() == 40);
  CHECK(largest_gap(n["reproduction"]["steps"], r.means) < 1e-6);

  // Each panel's half of the picture has ink: a drawing, not a blank.
  const Picture p = read_png(s.dir / "fig.png");
  REQUIRE(p.width == 2 * p.height);
  CHECK(inked_fraction(p, 0, 0, p.width / 2, p.height) > 0.03);
  CHECK(inked_fraction(p, p.width / 2, 0, p.width, p.height) > 0.03);
  const std::string svg = test::read_text(s.dir / "fig.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("factor 1") != std::string::npos);
}

TEST_CASE("show on S2 data: the reproduction's curve is drawn where the sphere panel's camera puts it",
          "[app][show]") {
  Scratch s;
  write_sphere_demos(s.dir / "sphere.csv");
  const ProcessRun fit = riemlab_run("fit " + s / "sphere.csv" + " --components 3 --quiet -o " + s / "gmm.json");
  INFO(fit.out << fit.err);
  REQUIRE(fit.exit_code == 0);
  const ProcessRun show = riemlab_run("show " + s / "gmm.json" + " --data " + s / "sphere.csv" + " -o " + s / "fig.png");
  INFO(show.out << show.err);
  REQUIRE(show.exit_code == 0);

  const json::Value n = json::parse_file((s.dir / "fig.json").string());
  REQUIRE(n["layout"]["panels"].size() == 2);
  REQUIRE(n["layout"]["panels"].at(1)["kind"].string() == "sphere");
  const Picture p = read_png(s.dir / "fig.png");
  REQUIRE(p.width == 2 * p.height);
  const render::Camera camera = scenes::camera_from_json(n["panels"].at(1)["camera"]);
  const render::Viewport panel{p.width / 2, p.height};
  const json::Value& steps = n["reproduction"]["steps"];
  REQUIRE(steps.size() == 100);
  int seen = 0, found = 0;
  for (std::size_t i = 0; i < steps.size(); i += 3) {
    const std::vector<double> mean = steps.at(i)["mean"].numbers(5);  // a, b, x, y, z
    const Eigen::Vector3d x(mean[2], mean[3], mean[4]);
    if (x.dot((camera.eye() - x).normalized()) < 0.3) continue;  // on the far side, or at the rim
    const auto pixel = camera.project(x, panel);
    REQUIRE(pixel);
    ++seen;
    found += orange_near(p, p.width / 2 + pixel->x(), pixel->y(), 3);
  }
  REQUIRE(seen >= 10);
  CHECK(found >= seen * 9 / 10);
  // And not everywhere: the sphere's antipode of the curve's middle holds no orange.
  const std::vector<double> middle = steps.at(50)["mean"].numbers(5);
  const Eigen::Vector3d away = -Eigen::Vector3d(middle[2], middle[3], 0.0).normalized();
  if (const auto pixel = camera.project(away, panel)) CHECK_FALSE(orange_near(p, p.width / 2 + pixel->x(), pixel->y(), 3));
}

TEST_CASE("show refuses bad input naming the file or the value", "[app][show]") {
  Scratch s;
  write_sphere_demos(s.dir / "sphere.csv");
  REQUIRE(riemlab_run("fit " + quoted(kReach) + " --components 3 --quiet -o " + s / "reach.json").exit_code == 0);

  const ProcessRun missing = riemlab_run("show " + s / "nothere.json" + " -o " + s / "fig.png");
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("nothere.json") != std::string::npos);

  const ProcessRun mismatch = riemlab_run("show " + s / "reach.json" + " --data " + s / "sphere.csv" + " -o " + s / "fig.png");
  CHECK(mismatch.exit_code == 1);
  CHECK(mismatch.err.find("R1xR2xS2") != std::string::npos);
  CHECK(mismatch.err.find("R1xR3xS3") != std::string::npos);

  // -o reach.png would write its numbers to reach.json, the model itself.
  const ProcessRun over_model = riemlab_run("show " + s / "reach.json" + " -o " + s / "reach.png");
  CHECK(over_model.exit_code == 1);
  CHECK(over_model.err.find("reach.json") != std::string::npos);
  CHECK(fs::file_size(s.dir / "reach.json") > 100);
  CHECK_FALSE(fs::exists(s.dir / "reach.png"));

  const ProcessRun not_png = riemlab_run("show " + s / "reach.json" + " -o " + s / "fig.jpg");
  CHECK(not_png.exit_code == 2);
  CHECK(not_png.err.find("fig.jpg") != std::string::npos);

  const ProcessRun bad_repro = riemlab_run("show " + s / "reach.json" + " --reproduction " + s / "r.txt" + " -o " + s / "fig.png");
  CHECK(bad_repro.exit_code == 2);
  CHECK(bad_repro.err.find("r.txt") != std::string::npos);
}

TEST_CASE("show's layout: a panel per factor but the input, in a grid for up to 8", "[app][show]") {
  const show::Layout three = show::plan_layout(Manifold::parse("R1xR3xS3xS2"), 0);
  CHECK(three.panels.size() == 3);
  CHECK(three.columns == 3);
  CHECK(three.rows == 1);
  const show::Layout eight = show::plan_layout(Manifold::parse("R1xR3xS3xS2xR2xS3xR3xS2xR1"), 0);
  CHECK(eight.panels.size() == 8);
  CHECK(eight.columns == 4);
  CHECK(eight.rows == 2);
  CHECK(eight.panels.at(1).position_factor == 1);  // S3 after R3: a pose
  try {
    (void)show::plan_layout(Manifold::parse("R1xR1xR1xR1xR1xR1xR1xR1xR1xR1"), 0);
    FAIL("nine factors to draw were laid out");
  } catch (const DataError& e) {
    CHECK(std::string(e.what()).find("R1xR1xR1xR1xR1xR1xR1xR1xR1xR1") != std::string::npos);
    CHECK(std::string(e.what()).find("9 factors") != std::string::npos);
  }
}
