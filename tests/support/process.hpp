// Running a shell command from a test and keeping what it printed: for the tests that drive the
// riemlab binary as a separate process (tests/app, tests/figures, tests/gui).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace riemlab::test {

struct ProcessRun {
  int exit_code = -1;  // -1 if the command did not exit normally (a signal)
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `command` with /bin/sh, stdin from /dev/null, stdout and stderr captured apart. To get both
// in `out`, in the order printed, end the command with "2>&1".
inline ProcessRun run_process(const std::string& command) {
  namespace fs = std::filesystem;
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() /
                       ("riemlab_process_" + std::to_string(::getpid()) + "_" +
                        std::to_string(counter++));
  fs::create_directories(dir);
  const std::string wrapped = "( " + command + " ) </dev/null >'" + (dir / "out").string() +
                              "' 2>'" + (dir / "err").string() + "'";
  const int status = std::system(wrapped.c_str());
  ProcessRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(dir / "out");
  r.err = read_text(dir / "err");
  fs::remove_all(dir);
  return r;
}

}  // namespace riemlab::test
