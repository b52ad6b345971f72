#!/bin/sh
# The compiler launcher when ccache is used (CMakeLists.txt): `ccache-launcher.sh CCACHE COMPILER
# ARGS...` runs ccache in depend mode with the sloppiness precompiled headers need, after removing
# the .gch that the command is about to write, if any.
#
# Depend mode (CCACHE_DEPEND): on a miss ccache takes the headers from the compiler's -MD output
# instead of running the preprocessor first; that preprocessing cost the cold `make run` 15 s
# (246 s against 231 s, fresh clones, empty caches). Hits then come from direct mode only, which
# is how every hit of a rebuild came anyway. It is not forced when the environment sets
# CCACHE_DEPEND or CCACHE_NODEPEND (CCACHE_NODEPEND=1 turns it off).
#
# Why: ccache takes a .gch lying beside a header given to -include for an input of the compile,
# and hashes it. When a precompiled header is rebuilt (any header in it touched, a branch
# switched), the stale .gch of the last build is hashed into the new compile's key, which then
# never matches the cached one; GCC's .gch files are not reproducible, so every translation unit
# reading the new one misses too, and a touched header recompiled all of them. Without the stale
# file the key is the cold build's, and the cached .gch (and everything after it) is a hit.
ccache=$1
shift
previous=
for argument; do
  if [ "$previous" = "-o" ]; then
    case $argument in *.gch) rm -f "$argument" ;; esac
  fi
  previous=$argument
done
if [ -z "${CCACHE_DEPEND+set}${CCACHE_NODEPEND+set}" ]; then
  export CCACHE_DEPEND=1
fi
CCACHE_SLOPPINESS=pch_defines,time_macros exec "$ccache" "$@"
