// Writes a figure as DIR/NAME.png and DIR/NAME.json (the numbers the picture shows). Both files
// are first written completely under unique temporary names beside their final ones and then
// renamed (io::OutputFile, engine/io/output_file.hpp), so a file under a final name is always
// complete: an interrupted or failed run leaves no half-written NAME.png or NAME.json behind.
#pragma once

#include <filesystem>
#include <string>

#include "app/figures/figure.hpp"
#include "render/image.hpp"

namespace riemlab::figures {

// Creates `dir` if needed and checks that files can be created in it. Throws std::runtime_error
// naming the folder and the reason.
void prepare_output_dir(const std::filesystem::path& dir);

// Returns the PNG's path. Throws FileError naming the file and the reason on failure.
std::filesystem::path write_figure(const std::filesystem::path& dir, const Figure& figure,
                                   const render::Image& image);

// Writes DIR/NAME.svg the same way (complete or not at all). Returns its path.
std::filesystem::path write_svg(const std::filesystem::path& dir, const std::string& name,
                                const std::string& svg);

}  // namespace riemlab::figures
