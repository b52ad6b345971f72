#!/usr/bin/env bash
# cmake/ccache-launcher.sh with precompiled headers, in a scratch folder with its own cache:
#   - a .gch compiled through it gets NAME.gch.sum, the BLAKE2 of its bytes;
#   - a file that reads the PCH is a cache hit the second time;
#   - after a header of the PCH changes and the PCH is rebuilt, its .sum changes and the file
#     that reads it is compiled again (a miss) into a program that sees the change: never a
#     stale hit from the old header.
#   test_ccache_launcher.sh LAUNCHER CCACHE CXX
set -euo pipefail
launcher=$1 ccache=$2 cxx=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export CCACHE_DIR=$work/cache CCACHE_NOHASHDIR=1 CCACHE_BASEDIR=$work
fail() { echo "FAIL: $*" >&2; exit 1; }
stat_of() { "$ccache" --print-stats | awk -v k="$1" '$1 == k { print $2 }'; }

value_header() { printf 'inline int answer() { return %s; }\n' "$1" > pch.hpp; }
printf 'int main() { return answer(); }\n' > main.cpp
build_pch() { "$launcher" "$ccache" "$cxx" -x c++-header pch.hpp -o pch.hpp.gch -MD -MF pch.d -fpch-preprocess; }
build_main() {
  "$launcher" "$ccache" "$cxx" -Winvalid-pch -fpch-preprocess -include pch.hpp -c main.cpp -o main.o -MD -MF main.d
  "$cxx" main.o -o main
}
run_main() { set +e; ./main; local rc=$?; set -e; echo "$rc"; }

value_header 7
build_pch
[ -s pch.hpp.gch.sum ] || fail "no pch.hpp.gch.sum beside pch.hpp.gch"
[ "$(cat pch.hpp.gch.sum)" = "$(b2sum < pch.hpp.gch)" ] || fail "pch.hpp.gch.sum is not b2sum of pch.hpp.gch"
first_sum=$(cat pch.hpp.gch.sum)
build_main
[ "$(run_main)" = 7 ] || fail "the program does not return the header's 7"
hits=$(stat_of direct_cache_hit)
build_main
[ "$(stat_of direct_cache_hit)" = $((hits + 1)) ] || fail "the second compile of main.cpp was not a direct hit"

sleep 1  # a new mtime for the header
value_header 8
build_pch
[ "$(cat pch.hpp.gch.sum)" != "$first_sum" ] || fail "pch.hpp.gch.sum did not change with the header"
[ "$(cat pch.hpp.gch.sum)" = "$(b2sum < pch.hpp.gch)" ] || fail "the new sum is not b2sum of the new .gch"
misses=$(stat_of cache_miss)
build_main
[ "$(stat_of cache_miss)" -gt "$misses" ] || fail "main.cpp was a hit after the PCH changed"
[ "$(run_main)" = 8 ] || fail "the program does not return the changed header's 8: a stale object"
echo "ok: sum written and changed with the PCH; hit when unchanged, miss and fresh object after"
