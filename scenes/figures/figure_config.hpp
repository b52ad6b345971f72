// The figures' configurations: scene files of kind "figure" in assets/figures/NAME.json (format:
// docs/scene-format.md, section "Figure scenes"), the same files the GUI opens.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "scenes/figures/figures.hpp"
#include "engine/io/json.hpp"

namespace riemlab::figures {

// The figures/ folder of riemlab's assets (engine/io/assets.hpp says where they are looked for).
// Throws FileError if none is found.
std::filesystem::path default_figure_dir();

// Reads DIR/NAME.json and checks that it is a figure scene for that figure:
// {"kind": "figure", "figure": NAME, "parameters": {...}, "camera": {...}}.
// Throws json::ParseError / json::IoError / json::TypeError naming the file.
json::Value load_figure_config(const std::filesystem::path& dir, std::string_view name);

// Checks a parsed scene file of kind "figure" (what load_figure_config checks after reading).
void check_figure_config(const json::Value& config, std::string_view name,
                         const std::string& source);

// Whether build_figure frames the figure's panels (Figure::framing): the explorer, which keeps
// its own camera, needs their framed cameras only when it switches to a panel.
enum class Framing { frame, skip };

// What build_figure does once the builder returned: frames the panels (Figure::framing, unless
// skipped) and records their cameras in the numbers ("cameras").
void finish_figure(Figure& figure, Framing framing = Framing::frame);

// entry.read(config): the figure's typed parameters, with any error's message placed in the
// source (json::located: "<source>:<line>: <path>: <problem>"); a key of the parameters that the
// reader did not look up is an error (with the likely misspelling named).
std::unique_ptr<FigureParameters> read_figure(const FigureEntry& entry, const json::Value& config,
                                              const std::string& source);

// parameters.build() and finish_figure, checked to be drawable (scenes::check_drawable).
Figure build_figure(const FigureParameters& parameters, const std::string& source,
                    Framing framing = Framing::frame);

// Sets figure.numbers["configuration"] to config["parameters"] (the parameters as the file
// wrote them), after the figure's name and caption.
void record_configuration(Figure& figure, const json::Value& config);

// Both, for a figure built from its file: the numbers also hold "configuration", the parameters
// as the file wrote them, and a cut-locus error names the points as written.
Figure build_figure(const FigureEntry& entry, const json::Value& config, const std::string& source,
                    Framing framing = Framing::frame);

}  // namespace riemlab::figures
