// A fresh folder under the system's temporary folder for one test, removed at its end.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <iterator>
#include <string>

namespace riemlab::test {

struct TempDir {
  std::filesystem::path path;
  // temp/riemlab_test_NAME_PID
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("riemlab_test_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(path),
                                                  std::filesystem::directory_iterator()));
  }
};

}  // namespace riemlab::test
