#!/bin/sh
# The compiler launcher when ccache is used (CMakeLists.txt): `ccache-launcher.sh CCACHE COMPILER
# ARGS...` runs ccache in depend mode with the settings precompiled headers need. A compile that
# writes a .gch (a precompiled header) first removes the stale .gch and its checksum, and after it
# writes the new checksum beside it (NAME.gch.sum).
#
# Depend mode (CCACHE_DEPEND): on a miss ccache takes the headers from the compiler's -MD output
# instead of running the preprocessor first; that preprocessing cost the cold `make run` 15 s
# (246 s against 231 s, fresh clones, empty caches). Hits then come from direct mode only, which
# is how every hit of a rebuild came anyway. It is not forced when the environment sets
# CCACHE_DEPEND or CCACHE_NODEPEND (CCACHE_NODEPEND=1 turns it off).
#
# The checksum (CCACHE_PCH_EXTSUM): ccache takes the .gch of a header given to -include for an
# input of every compile that reads it, and hashes it, 130-280 MB each time; with pch_external_
# checksum it hashes NAME.gch.sum instead, when that exists. A cache hit then took 0.01 s instead
# of 0.93 s (0.65 s of it system time reading the .gch) and a miss 0.4 s less, on a 2-core AMD
# EPYC VM (scenes/figures/fig_product.cpp). The sum is BLAKE2 of the .gch's bytes (b2sum, 0.3 s for
# 220 MB), so it changes exactly when the .gch does; a .gch without its .sum (a build stopped
# between the two) is hashed itself, as without the option. Not forced when the environment sets
# CCACHE_PCH_EXTSUM or CCACHE_NOPCH_EXTSUM.
#
# Why the stale files go: the .gch lying beside the header of a PCH being rebuilt (any header in
# it touched, a branch switched) is an input of that rebuild too, by the same rule, and would be
# hashed into its key, which then never matches the cached one; GCC's .gch files are not
# reproducible, so every translation unit reading the new one would miss too, and a touched header
# recompiled all of them. Without the stale file the key is the cold build's, and the cached .gch
# (and everything after it) is a hit.
ccache=$1
shift
previous=
pch=
for argument; do
  if [ "$previous" = "-o" ]; then
    case $argument in *.gch) pch=$argument ;; esac
  fi
  previous=$argument
done
if [ -z "${CCACHE_DEPEND+set}${CCACHE_NODEPEND+set}" ]; then
  export CCACHE_DEPEND=1
fi
if [ -z "${CCACHE_PCH_EXTSUM+set}${CCACHE_NOPCH_EXTSUM+set}" ]; then
  export CCACHE_PCH_EXTSUM=1
fi
export CCACHE_SLOPPINESS=pch_defines,time_macros
if [ -z "$pch" ]; then
  exec "$ccache" "$@"
fi
rm -f "$pch" "$pch.sum" "$pch.sum.tmp"
"$ccache" "$@" || exit
# Without b2sum (or on a full disk) no .sum is written, and the .gch is hashed as before.
{ b2sum < "$pch" > "$pch.sum.tmp" && mv -f "$pch.sum.tmp" "$pch.sum"; } 2>/dev/null ||
  rm -f "$pch.sum.tmp"
exit 0
