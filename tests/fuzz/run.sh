#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer targets with clang (address + undefined sanitizers, coverage on
# every library) in $BUILD (build-fuzz/) and runs each for $FUZZ_SECONDS seconds (default 60),
# with no input allowed above 1 GB or slower than 1 s (3 s for figure_config, which builds, frames
# and draws a whole figure: the shipped fig3b takes 1.2 s of it under the sanitizers, most of it
# framing). Installs clang and its runtime
# (libclang-rt-14-dev) if they are missing: fuzzing is a developer's tool, not part of the build.
#
#   FUZZ_TARGETS="scene_file json" FUZZ_SECONDS=600 make fuzz
#   FUZZ_MERGE=1 make fuzz      # then minimise each seed corpus in tests/fuzz/corpus/ (-merge=1)
#   FUZZ_ARGS="-fork=2 -ignore_timeouts=1" make fuzz   # more libFuzzer options, e.g. on a busy
#                               # machine: keep going past (load-induced) timeouts, record them
#
# Each target starts from its committed seeds (tests/fuzz/corpus/TARGET) and keeps what it grows
# in $BUILD/fuzz-corpus/TARGET. An input that crashes, leaks, hangs or exceeds the memory limit
# is written to $BUILD/fuzz-artifacts/TARGET/; commit it under tests/fuzz/regressions/TARGET/ with
# an .expect file (replay_main.cpp) once it is fixed. Exit status 1 if any target found one.
set -euo pipefail
cd "$(dirname "$0")/../.."

BUILD=${BUILD:-build-fuzz}
JOBS=${JOBS:-$(nproc)}
SECONDS_EACH=${FUZZ_SECONDS:-60}
TARGETS=${FUZZ_TARGETS:-"json scene_file figure_config pouring_csv gui_events command_line"}

need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "riemlab fuzz: installing ${need[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

flags="-O2 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DRIEMLAB_FUZZ=ON -DRIEMLAB_BUILD_BENCH=OFF > "$BUILD.configure.log" \
  || { cat "$BUILD.configure.log"; exit 1; }
built=()
for t in $TARGETS; do built+=("fuzz_$t"); done
cmake --build "$BUILD" -j "$JOBS" --target "${built[@]}"

found=0
summary=()
for t in $TARGETS; do
  work="$BUILD/fuzz-corpus/$t" artifacts="$BUILD/fuzz-artifacts/$t" log="$BUILD/fuzz-logs/$t.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  dict=()
  case $t in json|scene_file|figure_config|gui_events) dict=(-dict=tests/fuzz/json.dict) ;; esac
  timeout=1
  [ "$t" = figure_config ] && timeout=3
  echo "== fuzz_$t for ${SECONDS_EACH} s (log: $log)"
  status=0
  # shellcheck disable=SC2086
  "$BUILD/tests/fuzz/fuzz_$t" "${dict[@]}" -max_total_time="$SECONDS_EACH" -rss_limit_mb=1024 \
    -timeout="$timeout" -print_final_stats=1 -artifact_prefix="$artifacts/" ${FUZZ_ARGS:-} "$work" \
    "tests/fuzz/corpus/$t" > "$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  # With -fork, the final stats are the last job's; the parent's progress lines ("#N: cov: ...")
  # count every job's executions.
  forked=$(grep -ao '^#[0-9]*:' "$log" | tail -n 1 | tr -d '#:' || true)
  [ -n "$forked" ] && runs=$forked
  files=$(find "$work" -type f | wc -l)
  crashes=$(find "$artifacts" -type f | wc -l)
  line="fuzz_$t: $runs executions in ${SECONDS_EACH} s, corpus $files files, $crashes findings"
  if [ "$status" -ne 0 ] || [ "$crashes" -gt 0 ]; then
    found=1
    line="$line (exit $status; $(grep -m1 -E 'ERROR|broken promise|SUMMARY' "$log" || true))"
  fi
  echo "$line"
  summary+=("$line")
  if [ "${FUZZ_MERGE:-0}" = 1 ] && [ "$status" -eq 0 ]; then
    merged=$(mktemp -d)
    "$BUILD/tests/fuzz/fuzz_$t" "${dict[@]}" -merge=1 -rss_limit_mb=1024 -timeout="$timeout" "$merged" \
      "tests/fuzz/corpus/$t" "$work" >> "$log" 2>&1
    rm -f "tests/fuzz/corpus/$t"/*
    cp "$merged"/* "tests/fuzz/corpus/$t"/
    rm -rf "$merged"
    echo "   tests/fuzz/corpus/$t: minimised to $(ls "tests/fuzz/corpus/$t" | wc -l) files"
  fi
done
printf '%s\n' "" "riemlab fuzz summary:" "${summary[@]}"
exit $found
