#!/bin/sh
# Re-blesses the golden images of the figure tests (tests/figures/golden/NAME.png) after an
# intended change of a figure: draws every figure at the tests' size, as the golden test does,
# and writes the pictures as the new goldens. Review them (and `git diff --stat`) before
# committing.
#
#   ./scripts/bless-goldens.sh [BUILD_DIR]      (default build; also: make bless)
set -eu
build="${1:-build}"
root="$(cd "$(dirname "$0")/.." && pwd)"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
cmake --build "$build" --target figures_golden_test
test_binary="$build/tests/figures/figures_golden_test"
if [ ! -x "$test_binary" ]; then
  echo "bless-goldens: $test_binary not found (configure with RIEMLAB_BUILD_TESTS=ON)" >&2
  exit 1
fi
RIEMLAB_BLESS_GOLDENS=1 "$test_binary" "figures match their golden images" >/dev/null
echo "blessed the goldens in $root/tests/figures/golden:"
ls -l "$root/tests/figures/golden"
# Check that the new goldens pass.
"$test_binary"
