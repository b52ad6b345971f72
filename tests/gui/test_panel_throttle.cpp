// The panel beside a dragged view is drawn at most every 100 ms (PanelThrottle,
// app/gui/window_layers.hpp), with time given by the test rather than read from a clock.
#include <catch2/catch.hpp>

#include <chrono>

#include "app/gui/window_layers.hpp"

using riemlab::gui::PanelThrottle;
using namespace std::chrono_literals;

TEST_CASE("while the view is dragged the panel is drawn at most every interval", "[gui][panel]") {
  PanelThrottle throttle(100ms);
  const PanelThrottle::Clock::time_point t0{};
  // Nothing held yet: the panel wanted is drawn, even while dragging.
  CHECK(throttle.choose(std::nullopt, 1, true, t0 + 1s) == 1);
  // Dragging, the panel changes at every frame: the one held stays for 100 ms.
  CHECK(throttle.choose(1, 2, true, t0 + 1s + 16ms) == 1);
  CHECK(throttle.choose(1, 3, true, t0 + 1s + 99ms) == 1);
  CHECK(throttle.choose(1, 4, true, t0 + 1s + 100ms) == 4);  // drawn: the interval starts again
  CHECK(throttle.choose(4, 5, true, t0 + 1s + 150ms) == 4);
  CHECK(throttle.choose(4, 6, true, t0 + 1s + 200ms) == 6);
  // At rest every change is drawn at once, however soon after the last.
  CHECK(throttle.choose(6, 7, false, t0 + 1s + 201ms) == 7);
  CHECK(throttle.choose(7, 8, false, t0 + 1s + 202ms) == 8);
  // An unchanged panel does not restart the interval: dragging again 100 ms after the last draw
  // shows the new panel at once.
  CHECK(throttle.choose(8, 8, true, t0 + 1s + 290ms) == 8);
  CHECK(throttle.choose(8, 9, true, t0 + 1s + 302ms) == 9);
}
