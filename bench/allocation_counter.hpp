// The number of heap allocations this process has made (malloc, calloc, realloc, and so operator
// new and Eigen's dynamic matrices), counted by allocation_counter.cpp, which replaces glibc's
// entry points in the benchmark binary: a benchmark reports the allocations its loop makes per
// iteration (BM_GmrPerTick: none after the first query).
#pragma once

#include <cstdint>

namespace riemlab::bench {

std::uint64_t allocations();

}  // namespace riemlab::bench
