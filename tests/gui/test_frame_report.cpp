// The window loop's frame report (frame_times.hpp): frames split by kind, warm-up left out.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "app/gui/frame_times.hpp"

using namespace riemlab::gui;

TEST_CASE("the frame report summarises every kind of frame", "[gui]") {
  std::vector<FrameRecord> frames(5, FrameRecord{true, true, 500.0});  // warm-up, left out
  for (int i = 1; i <= 20; ++i) {
    FrameRecord f;
    f.input = i <= 10;
    f.drawn = i <= 15;
    f.total_ms = f.drawn ? 10.0 + i : 0.5;
    f.view_ms = f.drawn ? 6.0 : 0.0;
    frames.push_back(f);
  }
  const std::vector<std::string> lines = frame_report(frames, 5);
  REQUIRE(lines.size() > 5);
  CHECK_THAT(lines[0], Catch::Contains("over 20 frames"));
  const auto line_with = [&](const std::string& what) {
    for (const std::string& l : lines)
      if (l.find(what) != std::string::npos) return l;
    FAIL("no line with " << what);
    return std::string();
  };
  CHECK_THAT(line_with("frames with input:"), Catch::Contains("over 10 frames") && Catch::Contains("mean 15.50 ms"));
  CHECK_THAT(line_with("frames drawn:"), Catch::Contains("over 15 frames") && Catch::Contains("max 25.00 ms"));
  CHECK_THAT(line_with("3-D view:"), Catch::Contains("mean 6.00 ms"));
  CHECK_THAT(line_with("idle frames (nothing drawn):"), Catch::Contains("over 5 frames") && Catch::Contains("mean 0.50 ms"));
}

TEST_CASE("a report of idle frames only has no parts to show", "[gui]") {
  const std::vector<FrameRecord> frames(30, FrameRecord{false, false, 0.2});
  const std::vector<std::string> lines = frame_report(frames, 10);
  for (const std::string& l : lines) CHECK_THAT(l, !Catch::Contains("3-D view"));
  CHECK_THAT(lines.back(), Catch::Contains("CPU time"));
  CHECK_THAT(lines[2], Catch::Contains("none"));  // frames drawn
}
