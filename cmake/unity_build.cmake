# Unity builds: a library's sources are compiled RIEMLAB_UNITY_BATCH at a time, one compiler
# process per batch. Most of a riemlab translation unit's time goes to instantiating Eigen's and
# the engine's templates and to loading the precompiled header, once per process: four files in
# one process cost about half of what they cost apart (docs/development.md, "Build times").
#
# The sources of one batch share a translation unit, so two files of a library may not define
# the same name at file scope, even in anonymous namespaces (shared helpers go in a header). A
# file that needs flags of its own (SKIP_PRECOMPILE_HEADERS, COMPILE_OPTIONS) or whose compiler
# alone needs over ~600 MB is marked SKIP_UNITY_BUILD_INCLUSION where its target is defined:
# batched with others it would exceed the 800 MB that one compiler process may take.
#
# riemlab_unity(<target>) turns it on for <target>; -DRIEMLAB_UNITY=OFF compiles file by file.

option(RIEMLAB_UNITY "Compile each library's sources in batches (a CMake unity build)" ON)
set(RIEMLAB_UNITY_BATCH 4 CACHE STRING "Sources per translation unit of a unity build")

function(riemlab_unity target)
  if(RIEMLAB_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                          UNITY_BUILD_BATCH_SIZE ${RIEMLAB_UNITY_BATCH})
  endif()
endfunction()
