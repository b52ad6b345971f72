// The demonstrations file (engine/learn/demonstrations.hpp, docs/data-format.md): what it reads,
// what it repairs (quaternion sign flips, norms off by rounding) and every error, naming the line
// and the column.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "engine/io/csv.hpp"
#include "engine/learn/demonstrations.hpp"
#include "engine/learn/reach_generator.hpp"
#include "tests/engine/near.hpp"

namespace riemlab::learn {
namespace {

using Catch::Matchers::Contains;

const std::string kHeader = "# manifold: R1xR3xS3\ndemo,t,x,y,z,qw,qx,qy,qz\n";

DemonstrationSet parse(const std::string& text) { return parse_demonstrations_csv(text, "d.csv"); }

TEST_CASE("Demonstrations: rows grouped by label in order of appearance, the manifold from the "
          "comment", "[learn][csv]") {
  const DemonstrationSet s = parse(kHeader +
                                   "a,0,1,2,3,1,0,0,0\n"
                                   "b,0,4,5,6,0,1,0,0\n"
                                   "a,1,1.5,2,3,1,0,0,0\n");
  CHECK(s.manifold.key() == "R1xR3xS3");
  REQUIRE(s.demos.size() == 2);
  CHECK(s.demos[0].label == "a");
  CHECK(s.demos[0].points.cols() == 2);
  CHECK(s.demos[0].lines == std::vector<std::size_t>{3, 5});
  CHECK(s.demos[1].points.col(0)[4] == 0.0);
  CHECK(s.samples() == 3);
  CHECK(s.all_points().cols() == 3);
  CHECK(s.columns.front() == "t");
  // The manifold given by the caller, with no comment; a comment that disagrees is refused.
  const std::string plain = "demo,t,x\nk,0,1\n";
  CHECK(parse_demonstrations_csv(plain, "p.csv", Manifold::parse("R1xR1")).manifold.key() == "R1xR1");
  CHECK_RAISES(parse_demonstrations_csv(kHeader + "a,0,1,2,3,1,0,0,0\n", "d.csv",
                                        Manifold::parse("R1xR3")),
               csv::ParseError, Contains("d.csv:1:") && Contains("R1xR3xS3") && Contains("R1xR3"));
  CHECK_RAISES(parse(plain), csv::ParseError, Contains("no manifold given"));
}

TEST_CASE("Demonstrations: a quaternion that flips sign is made continuous and counted, a norm "
          "off by rounding is normalised", "[learn][csv]") {
  const DemonstrationSet s = parse(kHeader +
                                   "a,0,0,0,0,0.8,0.6,0,0\n"
                                   "a,1,0,0,0,-0.8,-0.6,0,0\n"
                                   "a,2,0,0,0,0.8,0.6,0,0\n"
                                   "b,0,0,0,0,0.8004,0.6,0,0\n");
  CHECK(s.sign_flips == 1);
  CHECK(s.demos[0].points(4, 1) == 0.8);  // negated back to the side of the previous sample
  CHECK(s.demos[0].points(4, 2) == 0.8);
  CHECK(s.normalised == 1);
  CHECK(s.demos[1].points.col(0).segment(4, 4).norm() == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("Demonstrations: every error names the file, the line and the column", "[learn][csv]") {
  CHECK_RAISES(parse(kHeader + "a,0,1,2,3,1.5,0,0,0\n"), csv::ParseError,
               Contains("d.csv:3:") && Contains("'qw'..'qz' (columns 6-9)") &&
                   Contains("norm 1.5"));
  CHECK_RAISES(parse(kHeader + "a,0,1,nan,3,1,0,0,0\n"), csv::ParseError,
               Contains("d.csv:3:") && Contains("column 4 (y)"));
  CHECK_RAISES(parse(kHeader + "a,0,1,2\n"), csv::ParseError, Contains("d.csv:3:"));
  CHECK_RAISES(parse("# manifold: R1xR3xS3\nt,x,y,z,qw,qx,qy,qz\n0,1,2,3,1,0,0,0\n"),
               csv::ParseError, Contains("no column named 'demo'"));
  CHECK_RAISES(parse("# manifold: R1xR3xS3\ndemo,t,x,y,z,qw,qx,qy\na,0,1,2,3,1,0,0\n"),
               csv::ParseError, Contains("7 coordinate columns") && Contains("R1: 1, R3: 3, S3: 4"));
  CHECK_RAISES(parse(kHeader + ",0,1,2,3,1,0,0,0\n"), csv::ParseError,
               Contains("column 'demo' (1) is empty"));
  CHECK_RAISES(parse(kHeader), csv::ParseError, Contains("no samples"));
  CHECK_RAISES(parse("# manifold: R1xQ3\ndemo,t\n"), csv::ParseError,
               Contains("d.csv:1:") && Contains("unknown factor 'Q3'"));
  CHECK_RAISES(parse(kHeader + "a,0,1e12,2,3,1,0,0,0\n"), csv::ParseError, Contains("beyond"));
  CHECK_RAISES(parse("# manifold: S2\ndemo,x,y,demo\na,1,0,0\n"), csv::ParseError,
               Contains("two columns are named 'demo'"));
}

TEST_CASE("Demonstrations: written and read back, the same numbers bit for bit", "[learn][csv]") {
  const Reach reach = make_reach();
  std::ostringstream out;
  write_demonstrations_csv(out, reach.demos, {"a comment"});
  const DemonstrationSet back = parse_demonstrations_csv(out.str(), "back.csv");
  REQUIRE(back.demos.size() == reach.demos.demos.size());
  CHECK(back.columns == reach.demos.columns);
  // The generator's -q samples, made continuous: each sample is flipped when it disagrees with the
  // previous one as read (simulated here on the written numbers).
  int expected_flips = 0;
  for (const Demonstration& d : reach.demos.demos) {
    Eigen::Vector4d previous = d.points.col(0).segment<4>(4);
    for (Eigen::Index i = 1; i < d.points.cols(); ++i) {
      Eigen::Vector4d q = d.points.col(i).segment<4>(4);
      if (q.dot(previous) < 0.0) q = -q, ++expected_flips;
      previous = q;
    }
  }
  CHECK(back.sign_flips == expected_flips);
  CHECK(expected_flips > 0);
  CHECK(back.normalised == 0);              // written exactly: nothing off unit norm
  for (std::size_t d = 0; d < back.demos.size(); ++d) {
    const Eigen::MatrixXd& written = reach.demos.demos[d].points;
    const Eigen::MatrixXd& read = back.demos[d].points;
    for (Eigen::Index i = 0; i < read.cols(); ++i) {
      Eigen::VectorXd w = written.col(i);
      if (w.segment(4, 4).dot(read.col(i).segment(4, 4)) < 0.0) w.segment(4, 4) *= -1.0;
      CHECK(read.col(i) == w);
    }
  }
  // Default names when the set has none: numbered per factor.
  CHECK(default_columns(Manifold::parse("R2xS2xS3")) ==
        std::vector<std::string>{"r1_0", "r2_0", "x_1", "y_1", "z_1", "qw_2", "qx_2", "qy_2", "qz_2"});
}

TEST_CASE("The reach generator is a function of its options alone", "[learn][generator]") {
  const Reach a = make_reach(), b = make_reach();
  REQUIRE(a.demos.demos.size() == 8);
  for (std::size_t d = 0; d < a.demos.demos.size(); ++d) CHECK(a.demos.demos[d].points == b.demos.demos[d].points);
  ReachOptions other;
  other.seed = 7;
  CHECK(make_reach(other).demos.demos[0].points != a.demos.demos[0].points);
  // Each demonstration starts at its start frame's origin and ends at its end frame's.
  for (std::size_t d = 0; d < a.demos.demos.size(); ++d) {
    const Eigen::MatrixXd& x = a.demos.demos[d].points;
    const Eigen::VectorXd start = a.frames[d][0].to_local(x.col(0));
    const Eigen::VectorXd end = a.frames[d][1].to_local(x.col(x.cols() - 1));
    CHECK(start.segment(1, 3).norm() < 0.02);  // metres: the position noise
    CHECK(end.segment(1, 3).norm() < 0.02);
  }
  ReachOptions bad;
  bad.samples = 1;
  CHECK_RAISES(make_reach(bad), Error, Contains("2 to 10000 samples"));
}

}  // namespace
}  // namespace riemlab::learn
