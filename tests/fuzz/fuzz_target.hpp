// The shape of every fuzz target in this folder. A target reads one input as a user would hand
// it to riemlab (a scene file, a figure configuration, a CSV, an events file, a command line) and
// returns its outcome as text: "ok: <what was built>" or "error: <the message the user sees>".
// LLVMFuzzerTestOneInput, which libFuzzer calls, is fuzz_outcome with the result dropped; the
// replay driver (replay_main.cpp) holds the outcome of each committed input against its
// expectation. A broken promise (an exception of a type the program does not report as an input
// error, a NaN in what would be drawn, a message that names nothing) is not an outcome: it is
// reported by broken_promise(), which aborts, so that the fuzzer records the input as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input);

// Prints "broken promise: <what>" and aborts.
[[noreturn]] void broken_promise(const std::string& what);

// "error: <message>", after checking that the message is not empty.
std::string error_outcome(const char* message);

}  // namespace riemlab::fuzz

// Defines LLVMFuzzerInitialize, which libFuzzer calls once before the first input, to run `warm`.
#define RIEMLAB_FUZZ_INITIALIZE(warm)                                   \
  extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) { \
    warm();                                                             \
    return 0;                                                           \
  }

// Defines LLVMFuzzerTestOneInput for the fuzz_outcome of this translation unit.
#define RIEMLAB_FUZZ_ENTRY_POINT                                                        \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {   \
    (void)riemlab::fuzz::fuzz_outcome(                                                  \
        std::string_view(reinterpret_cast<const char*>(data), size));                   \
    return 0;                                                                           \
  }
