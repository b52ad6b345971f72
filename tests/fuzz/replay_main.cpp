// The replay driver: a fuzz target's entry point with a main() that runs it on committed inputs,
// as an ordinary test of the normal build (tests/fuzz/CMakeLists.txt).
//
//   fuzz_replay_TARGET [-v] PATH...
//
// Each PATH is an input file, or a folder whose files are all inputs. Every input goes through
// LLVMFuzzerTestOneInput, as the fuzzer ran it. An input with an expectation beside it,
// INPUT.expect, must also have the outcome it describes:
//
//   # the issue's crash 1: a covariance given as []          (comment lines)
//   error                                                     (or: ok)
//   contains: parameters.gaussians[0].covariance              (any number of lines: each must be
//   contains: no rows                                          part of the outcome's text)
//
// An input too large to commit as it is (the issue's chart line of 500,000 points) is committed
// as a pattern, in a file whose name contains ".repeat.": every
//
//   @@repeat N@@TEXT@@end@@
//
// stands for N copies of TEXT separated by ", ", in which @@i@@ is the copy's index (0 to N-1)
// and @@i%K@@ that index modulo K. ([@@repeat 3@@[@@i@@, @@i%2@@]@@end@@] is [[0, 0], [1, 1], [2, 0]].)
//
// -v prints the outcome of every input, expectation or not. Exit status 0 if every input met its
// expectation, 1 otherwise.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool is_input(const fs::path& path) {
  const std::string name = path.filename().string();
  return path.extension() != ".expect" && name != "README.md" && name.front() != '.';
}

// The input a ".repeat." file stands for (see the top of this file).
std::string expand(const std::string& pattern) {
  std::string out;
  std::size_t at = 0;
  const std::string open = "@@repeat ", close = "@@end@@";
  for (std::size_t start; (start = pattern.find(open, at)) != std::string::npos;) {
    out.append(pattern, at, start - at);
    const std::size_t count_end = pattern.find("@@", start + open.size());
    const std::size_t end = pattern.find(close, count_end);
    if (count_end == std::string::npos || end == std::string::npos) {
      throw std::runtime_error("an unterminated @@repeat N@@...@@end@@");
    }
    const long long n = std::stoll(pattern.substr(start + open.size(), count_end - start - open.size()));
    const std::string text = pattern.substr(count_end + 2, end - count_end - 2);
    for (long long i = 0; i < n; ++i) {
      if (i > 0) out += ", ";
      for (std::size_t k = 0; k < text.size();) {
        if (text.compare(k, 5, "@@i@@") == 0) {
          out += std::to_string(i);
          k += 5;
        } else if (text.compare(k, 4, "@@i%") == 0) {
          const std::size_t stop = text.find("@@", k + 4);
          out += std::to_string(i % std::stoll(text.substr(k + 4, stop - k - 4)));
          k = stop + 2;
        } else {
          out += text[k++];
        }
      }
    }
    at = end + close.size();
  }
  out.append(pattern, at, std::string::npos);
  return out;
}

// Empty if `outcome` meets the expectation in `expect`, otherwise what it missed.
std::string unmet(const std::string& expect, const std::string& outcome) {
  std::istringstream lines(expect);
  std::string line, kind;
  std::string missed;
  while (std::getline(lines, line)) {
    if (line.empty() || line.front() == '#') continue;
    if (kind.empty()) {
      kind = line;
      if (kind != "ok" && kind != "error") return "the expectation's first line is not ok or error";
      if (outcome.rfind(kind + ":", 0) != 0) missed += "expected an outcome '" + kind + "'; ";
      continue;
    }
    const std::string prefix = "contains: ";
    if (line.rfind(prefix, 0) != 0) return "an expectation line is not 'contains: ...': " + line;
    const std::string part = line.substr(prefix.size());
    if (outcome.find(part) == std::string::npos) missed += "expected it to contain '" + part + "'; ";
  }
  if (kind.empty()) return "the expectation is empty";
  return missed;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> inputs;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "-v") {
      verbose = true;
      continue;
    }
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& entry : fs::directory_iterator(p)) {
        if (entry.is_regular_file() && is_input(entry.path())) inputs.push_back(entry.path());
      }
    } else {
      inputs.push_back(p);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::fprintf(stderr, "usage: %s INPUT-OR-FOLDER...  (no inputs found)\n", argv[0]);
    return 1;
  }
  int failures = 0;
  for (const fs::path& input : inputs) {
    if (!fs::is_regular_file(input)) {
      std::printf("FAIL %s: no such file\n", input.c_str());
      ++failures;
      continue;
    }
    const std::string data = input.filename().string().find(".repeat.") != std::string::npos
                                 ? expand(read_all(input))
                                 : read_all(input);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
    const fs::path expect_path = input.string() + ".expect";
    if (!fs::exists(expect_path)) {
      if (verbose) {
        std::printf("ran  %s\n     outcome: %.600s\n", input.c_str(),
                    riemlab::fuzz::fuzz_outcome(data).c_str());
      } else {
        std::printf("ran  %s\n", input.c_str());
      }
      continue;
    }
    const std::string outcome = riemlab::fuzz::fuzz_outcome(data);
    const std::string missed = unmet(read_all(expect_path), outcome);
    std::printf("%s %s\n     outcome: %.600s\n", missed.empty() ? "ok  " : "FAIL", input.c_str(),
                outcome.c_str());
    if (!missed.empty()) {
      std::printf("     %s\n", missed.c_str());
      ++failures;
    }
  }
  std::printf("%zu inputs, %d failed\n", inputs.size(), failures);
  return failures == 0 ? 0 : 1;
}
