// Finding the data files that come with riemlab (the assets/ folder: figures/ holds the figures'
// scene files, bimanual/ the pouring demonstrations, scenes/ example scenes) without a path baked
// in at build time, so that a copied or moved checkout, or an installed program, reads its own.
//
// The places tried, in order; the first folder holding figures/ and bimanual/ wins:
//   1. $RIEMLAB_ASSETS, if set;
//   2. assets/ beside the program (or the shared library holding the engine, such as the Python
//      module) or up to four folders above it (from build/app/riemlab that is
//      ../../assets, the checkout's; a test binary in build/tests/app/ finds the same);
//   3. the installed copy, ../share/riemlab/assets from the program's folder;
//   4. assets/ in the working directory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace riemlab::io {

// Every place tried, in order, whether it holds the assets or not.
std::vector<std::filesystem::path> asset_candidates();

// The first usable place, if any.
std::optional<std::filesystem::path> find_assets_dir();

// The assets folder. Throws FileError listing the places tried if none holds it.
std::filesystem::path assets_dir();

// A few lines for --help: where assets are looked for and which folder is used.
std::string describe_asset_search();

}  // namespace riemlab::io
