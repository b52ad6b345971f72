#include "engine/io/assets.hpp"

#include <cstdlib>
#include <string_view>
#include <system_error>

#include <dlfcn.h>

#include "engine/io/file_error.hpp"

namespace riemlab::io {

namespace {

namespace fs = std::filesystem;

constexpr int kFoldersAboveProgram = 4;

bool holds_assets(const fs::path& folder) {
  std::error_code ignored;
  return fs::is_directory(folder / "figures", ignored) &&
         fs::is_directory(folder / "bimanual", ignored);
}

// The folder of the binary this code was linked into: the running program, from /proc/self/exe
// (Linux), which names the real file even when the program was started through a symbolic link
// or from another directory; or, when the engine is part of a shared library (the Python module,
// build/python/riemlab.*.so), that library's folder, from dladdr.
std::optional<fs::path> program_folder() {
  static const char anchor = 0;  // an address inside this binary
  Dl_info info{};
  if (dladdr(&anchor, &info) != 0 && info.dli_fname != nullptr &&
      std::string_view(info.dli_fname).find(".so") != std::string_view::npos) {
    std::error_code error;
    const fs::path library = fs::weakly_canonical(info.dli_fname, error);
    if (!error) return library.parent_path();
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  return exe.parent_path();
}

}  // namespace

std::vector<fs::path> asset_candidates() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("RIEMLAB_ASSETS"); env != nullptr && *env != '\0')
    candidates.emplace_back(env);
  if (const auto program = program_folder()) {
    fs::path above = *program;
    for (int level = 0; level <= kFoldersAboveProgram; ++level) {
      candidates.push_back(above / "assets");
      if (above == above.parent_path()) break;  // the root
      above = above.parent_path();
    }
    candidates.push_back((*program / ".." / "share" / "riemlab" / "assets").lexically_normal());
  }
  std::error_code error;
  const fs::path here = fs::current_path(error);
  if (!error) candidates.push_back(here / "assets");
  return candidates;
}

std::optional<fs::path> find_assets_dir() {
  for (const fs::path& folder : asset_candidates())
    if (holds_assets(folder)) return folder;
  return std::nullopt;
}

fs::path assets_dir() {
  if (auto found = find_assets_dir()) return *found;
  std::string tried;
  for (const fs::path& folder : asset_candidates()) tried += "\n  " + folder.string();
  throw FileError("cannot find riemlab's assets folder (one holding figures/ and bimanual/); "
                  "looked in:" + tried + "\nset RIEMLAB_ASSETS to the assets folder of a checkout");
}

std::string describe_asset_search() {
  const char* env = std::getenv("RIEMLAB_ASSETS");
  const auto program = program_folder();
  std::string text = "assets (the figures' scene files, the demonstrations) are looked for in\n"
                     "  $RIEMLAB_ASSETS (" +
                     std::string(env != nullptr && *env != '\0' ? env : "not set") + "),\n";
  if (program) {
    text += "  assets/ in the program's folder " + program->string() + " or up to " +
            std::to_string(kFoldersAboveProgram) + " folders above it,\n  " +
            (*program / ".." / "share" / "riemlab" / "assets").lexically_normal().string() +
            ",\n";
  }
  text += "  assets/ in the working directory;\n";
  const auto found = find_assets_dir();
  text += found ? "  found: " + found->string() + "\n"
                : std::string("  found: none (set RIEMLAB_ASSETS to the assets folder)\n");
  return text;
}

}  // namespace riemlab::io
