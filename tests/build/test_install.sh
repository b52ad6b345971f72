#!/usr/bin/env bash
# The engine as an installed package (docs/embedding.md): installs it into a temporary prefix,
# builds the page's example program with the page's CMakeLists.txt against it (find_package),
# and runs it on a model fitted to the bundled reach data: its 100 ticks must be GMR's answers,
# those of `riemlab reproduce` at the same times.
#
#   test_install.sh SOURCE_DIR BUILD_DIR RIEMLAB_BINARY CMAKE CXX_COMPILER
set -euo pipefail
source_dir=$1 build_dir=$2 riemlab=$3 cmake=$4 cxx=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$cmake" --install "$build_dir" --component engine --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/lib/cmake/riemlab/riemlabConfig.cmake"
test -f "$work/prefix/include/riemlab/engine/manifold/manifold.hpp"

# The page's CMakeLists.txt (the cmake block with find_package) and its C++ program.
mkdir "$work/example"
awk '/^```cmake$/ {keep = 1; next} /^```$/ {keep = 0} keep' "$source_dir/docs/embedding.md" \
  >"$work/example/CMakeLists.txt"
awk '/^```cpp$/ {keep = 1; next} /^```$/ {keep = 0} keep' "$source_dir/docs/embedding.md" \
  >"$work/example/main.cpp"
grep -q "find_package(riemlab" "$work/example/CMakeLists.txt"
grep -q "gmr.predict" "$work/example/main.cpp"

"$cmake" -S "$work/example" -B "$work/example/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_COMPILER="$cxx" >"$work/configure.log"
"$cmake" --build "$work/example/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }

"$riemlab" fit "$source_dir/assets/demos/reach.csv" --components 3 --quiet -o "$work/model.json" \
  >/dev/null
"$work/example/build/my_robot" "$work/model.json" >"$work/ticks.txt"
"$riemlab" reproduce "$work/model.json" --at 0:1:100 -o "$work/reference.csv" >/dev/null
test "$(wc -l <"$work/ticks.txt")" -eq 100
# The same numbers at the example's 4 decimals: t, x, y, z.
awk -F, 'NR > 1 {printf "%.2f %.4f %.4f %.4f\n", $1, $2, $3, $4}' "$work/reference.csv" \
  >"$work/expected.txt"
diff "$work/expected.txt" "$work/ticks.txt"
echo "installed, built against and ran: 100 ticks equal to riemlab reproduce"
