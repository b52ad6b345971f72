#!/usr/bin/env bash
# The application rows of the benchmark table (issue 15), which Google Benchmark cannot time:
#   - `riemlab figures`, all 16 at 1024x1024, the whole process (wall and CPU time);
#   - the explorer under Xvfb at 1280x800 (--report-frame-times): idle (no input: nothing should
#     be drawn), orbiting the fig3a heatmap (bench/gui_orbit_events.json: a 200-frame drag of the
#     background), dragging one of its means (bench/gui_drag_events.json, 100 frames: each one
#     rebuilds the figure, bakes its field and draws) and dragging fig9's joint mean
#     (bench/gui_fig9_drag_events.json, 100 frames: each one conditions at 13 inputs, twice);
#   - the explorer's CPU use while it waits for input, live (no --frames), over 5 seconds.
# With a second build folder, each row is measured for both, one after the other, in this run.
#
#   bench/app_benchmarks.sh BUILD [OTHER_BUILD]      e.g. bench/app_benchmarks.sh build /tmp/before/build
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
builds=("$@")
[ ${#builds[@]} -eq 0 ] && builds=(build)
scene="$root/assets/figures/fig3a.json"
events="$here/gui_orbit_events.json"
drag_events="$here/gui_drag_events.json"
fig9_scene="$root/assets/figures/fig9.json"
fig9_drag_events="$here/gui_fig9_drag_events.json"
xvfb=(xvfb-run -a -s "-screen 0 1280x800x24")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) CPUs; load:$(uptime | sed 's/.*load average://')"
for build in "${builds[@]}"; do
  bin="$build/app/riemlab"
  [ -x "$bin" ] || { echo "no $bin" >&2; exit 1; }
  echo "== $bin"
  # The figures, whole process.
  /usr/bin/time -f "figures: 16 at 1024x1024 in %e s wall, %U s user + %S s system CPU" \
    "$bin" figures --out "$work/figures" --quiet > "$work/figures.log" 2> "$work/figures.time" || {
      cat "$work/figures.log" "$work/figures.time" >&2; exit 1; }
  cat "$work/figures.time"
  du -sb "$work/figures" | awk '{printf "figures: %.0f kB of PNG + JSON\n", $1 / 1000}'
  if ! command -v xvfb-run > /dev/null; then
    echo "xvfb-run is missing (apt-get install xvfb): no GUI rows"
    continue
  fi
  # The explorer driven frame by frame: idle, then orbiting.
  echo "gui, idle (no input, 200 frames):"
  "${xvfb[@]}" "$bin" gui --scene "$scene" --frames 200 --report-frame-times 2>&1 | grep 'frame' || true
  echo "gui, orbiting fig3a (a drag of 200 frames):"
  "${xvfb[@]}" "$bin" gui --scene "$scene" --frames 240 --events "$events" --report-frame-times 2>&1 \
    | grep 'frame' || true
  echo "gui, dragging a mean of fig3a (100 frames):"
  "${xvfb[@]}" "$bin" gui --scene "$scene" --frames 140 --events "$drag_events" --report-frame-times 2>&1 \
    | grep 'frame' || true
  echo "gui, dragging the joint mean of fig9 (100 frames):"
  "${xvfb[@]}" "$bin" gui --scene "$fig9_scene" --frames 140 --events "$fig9_drag_events" \
    --report-frame-times 2>&1 | grep 'frame' || true
  # Live and idle: CPU time used over 5 s once the window is up.
  "${xvfb[@]}" "$bin" gui --scene "$scene" > "$work/live.log" 2>&1 &
  runner=$!
  sleep 4
  pid="$(pgrep -P "$runner" -f " gui --scene " || true)"  # the explorer, xvfb-run's child
  if [ -n "$pid" ]; then
    ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
    before="$(ticks "$pid")"
    sleep 5
    after="$(ticks "$pid")"
    awk -v t="$((after - before))" -v hz="$(getconf CLK_TCK)" \
      'BEGIN {printf "gui, live and idle: %.2f s of CPU in 5 s (%.1f%% of a core)\n", t / hz, 100 * t / hz / 5}'
    kill "$pid"
  else
    echo "gui, live: the process did not start (see $work/live.log)"
  fi
  wait "$runner" || true
done
