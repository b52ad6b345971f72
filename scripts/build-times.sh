#!/usr/bin/env bash
# Where the build time goes: configures a fresh build directory, builds it from scratch with
# ccache disabled, timing every compiler and linker process, and prints the slowest translation
# units with their CPU seconds (user + sys), wall seconds and peak memory (max RSS), then the
# totals of each phase.
#
#   scripts/build-times.sh [BUILD_DIR]      default build-times/ (deleted and recreated)
#
# Environment: JOBS (default 2), TOP (how many TUs to list, default 10), CMAKE_ARGS (more
# configure options, e.g. "-DRIEMLAB_BUILD_BENCH=OFF"), PHASES (default "riemlab all": the
# targets built one after the other, so the first phase is what `make run` builds and the
# rest what `make test` adds).
#
# CPU seconds barely change with the machine's load; wall seconds do. On an idle machine with
# JOBS cores the wall time of a phase is about its CPU seconds / JOBS (linking is mostly serial).
# The log of every process (one line each: wall user sys maxrss_kb kind output) stays in
# BUILD_DIR/build-times.log.
set -euo pipefail

# The launcher mode: `build-times.sh --measure LOG KIND command...` runs the command under
# /usr/bin/time and appends its numbers to LOG. CMake calls it for every compile and link.
if [ "${1:-}" = "--measure" ]; then
  log=$2 kind=$3
  shift 3
  out="?"
  args=("$@")
  for ((i = 0; i < ${#args[@]} - 1; ++i)); do
    if [ "${args[i]}" = "-o" ]; then out=${args[i + 1]}; fi
  done
  [[ $out == /* ]] || out=$PWD/$out  # CMake's makefiles run each command in the target's folder
  numbers=$(mktemp)
  rc=0
  /usr/bin/time -f '%e %U %S %M' -o "$numbers" "$@" || rc=$?
  printf '%s %s %s\n' "$(tail -n 1 "$numbers")" "$kind" "$out" >>"$log"
  rm -f "$numbers"
  exit "$rc"
fi

if [ ! -x /usr/bin/time ]; then
  echo "build-times.sh needs /usr/bin/time (Debian package 'time': scripts/install-deps.sh)" >&2
  exit 1
fi

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(dirname "$here")
build=${1:-$source_dir/build-times}
jobs=${JOBS:-2}
top=${TOP:-10}
phases=${PHASES:-riemlab all}
log=$build/build-times.log
self=$here/build-times.sh

rm -rf "$build"
mkdir -p "$build"
export CCACHE_DISABLE=1
# shellcheck disable=SC2086
cmake -S "$source_dir" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  "-DCMAKE_CXX_COMPILER_LAUNCHER=$self;--measure;$log;compile" \
  "-DCMAKE_CXX_LINKER_LAUNCHER=$self;--measure;$log;link" ${CMAKE_ARGS:-} >"$build/configure.log"
: >"$log"

# Phase summaries: name, wall seconds, and the log lines it added.
summary=()
for target in $phases; do
  first=$(($(wc -l <"$log") + 1))
  start=$EPOCHREALTIME
  if [ "$target" = all ]; then
    cmake --build "$build" -j "$jobs" >"$build/build-$target.log"
  else
    cmake --build "$build" -j "$jobs" --target "$target" >"$build/build-$target.log"
  fi
  wall=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
  summary+=("$target $wall $first $(wc -l <"$log")")
done

# A readable name for an object file: the source it was compiled from, relative to the tree
# (CMake's objects are <dir>/CMakeFiles/<target>.dir/<source>.o), with the target for a PCH.
name_of() {
  local out=${1#"$build"/}
  if [[ $out == *cmake_pch* ]]; then
    out=${out%%/cmake_pch*}
    out="PCH of ${out##*/CMakeFiles/}"
    echo "${out%.dir}"
    return
  fi
  local dir=${out%%/CMakeFiles/*} rest=${out#*/CMakeFiles/*.dir/}
  [[ $out == CMakeFiles/* ]] && dir="" rest=${out#CMakeFiles/*.dir/}
  rest=${rest%.o}
  [[ $rest == /* ]] && { echo "$rest"; return; }  # a source outside the tree
  echo "${dir:+$dir/}$rest"
}

echo
echo "The $top slowest translation units (CPU = user + sys seconds, peak = max RSS of the compiler):"
printf '%8s %8s %9s  %s\n' "CPU s" "wall s" "peak MB" "translation unit"
grep ' compile ' "$log" | awk '{ printf "%.1f %.1f %.0f %s\n", $2 + $3, $1, $4 / 1024, $6 }' |
  sort -k1,1 -g -r | head -n "$top" | while read -r cpu wall peak out; do
    printf '%8s %8s %9s  %s\n' "$cpu" "$wall" "$peak" "$(name_of "$out")"
  done

echo
echo "The 5 slowest links:"
grep ' link ' "$log" | awk '{ printf "%.1f %.1f %.0f %s\n", $2 + $3, $1, $4 / 1024, $6 }' |
  sort -k1,1 -g -r | head -n 5 | while read -r cpu wall peak out; do
    printf '%8s %8s %9s  %s\n' "$cpu" "$wall" "$peak" "${out#"$build"/}"
  done

echo
printf '%-10s %9s %9s %9s %6s %6s %12s\n' phase "wall s" "CPU s" "CPU/$jobs" TUs links "max peak MB"
for s in "${summary[@]}"; do
  read -r target wall first last <<<"$s"
  sed -n "${first},${last}p" "$log" | awk -v t="$target" -v w="$wall" -v j="$jobs" '
    { cpu += $2 + $3; if ($4 > peak) peak = $4; if ($5 == "compile") tus++; else links++ }
    END { printf "%-10s %9.1f %9.1f %9.1f %6d %6d %12.0f\n", t, w, cpu, cpu / j, tus, links, peak / 1024 }'
done
awk -v j="$jobs" '{ cpu += $2 + $3; if ($4 > peak) peak = $4 }
  END { printf "%-10s %9s %9.1f %9.1f %6s %6s %12.0f\n", "total", "", cpu, cpu / j, "", "", peak / 1024 }' "$log"
echo "(every process: $log)"
