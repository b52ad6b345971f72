// riemlab.figure(name, size) and riemlab.render(scene): the paper's figures and any scene file,
// drawn headlessly (OSMesa) into numpy arrays (H, W, 4) uint8, with the numbers a figure shows.
#include <pybind11/stl.h>

#include <cstring>
#include <string>
#include <utility>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/camera_json.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/scene_file.hpp"
#include "engine/errors.hpp"
#include "python/src/json_objects.hpp"
#include "python/src/py_objects.hpp"
#include "python/src/render_worker.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

// Each side within the `riemlab figures` bounds, and at most 4096 x 4096 pixels in all (a 4x
// multisampled framebuffer of that size already takes about 0.5 GB).
constexpr long kMaxPixels = 4096L * 4096L;

std::pair<int, int> read_size(py::handle size, int low, int high) {
  if (!py::isinstance<py::sequence>(size) || py::isinstance<py::str>(size) || py::len(size) != 2)
    throw py::type_error("size: expected (width, height), got " + py::repr(size).cast<std::string>());
  const py::sequence s = py::reinterpret_borrow<py::sequence>(size);
  const int w = static_cast<int>(read_integer(s[0], "size: width", low, high));
  const int h = static_cast<int>(read_integer(s[1], "size: height", low, high));
  if (static_cast<long>(w) * h > kMaxPixels)
    throw py::value_error("size: " + std::to_string(w) + "x" + std::to_string(h) +
                          " is more than 4096 x 4096 pixels");
  return {w, h};
}

std::string figure_names() {
  std::string out;
  for (const figures::FigureEntry& f : figures::registry())
    out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

const figures::FigureEntry& entry_named(const std::string& name) {
  const figures::FigureEntry* e = figures::find_figure(name);
  if (!e) throw py::value_error("no figure '" + name + "' (the figures: " + figure_names() + ")");
  return *e;
}

// figures::build_figure (scenes/figures/figure_config.cpp), keeping the type of the builder's
// exception, so that a bad configuration is a riemlab.DomainError, CovarianceError, ... in Python
// rather than a RuntimeError; the message is prefixed the same way ("<source>: <figure>: ...").
figures::Figure build(const figures::FigureEntry& entry, const json::Value& config,
                      const std::string& source) {
  const std::string prefix = source + ": " + std::string(entry.name) + ": ";
  try {
    figures::Figure figure = entry.read(config)->build();
    figures::finish_figure(figure);
    figures::record_configuration(figure, config);
    return figure;
  } catch (const DomainError& e) {
    throw DomainError(prefix + e.what());
  } catch (const CovarianceError& e) {
    throw CovarianceError(prefix + e.what());
  } catch (const DimensionError& e) {
    throw DimensionError(prefix + e.what());
  } catch (const DataError& e) {
    throw DataError(prefix + e.what());
  } catch (const ConvergenceError& e) {
    throw ConvergenceError(prefix + e.what());
  } catch (const json::TypeError& e) {
    throw json::TypeError(prefix + e.what());
  } catch (const scenes::SceneFileError& e) {
    throw scenes::SceneFileError(prefix + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(prefix + e.what());
  }
}

py::array_t<std::uint8_t> to_array(const render::Image& image) {
  py::array_t<std::uint8_t> out({image.height, image.width, 4});
  std::memcpy(out.mutable_data(), image.rgba.data(), image.rgba.size());
  return out;
}

// The picture, and what drew it (the headless backend and GL renderer, as the program's
// NAME.json records them) when `drawn_by` is given.
render::Image draw_figure(const figures::Figure& figure, int width, int height,
                          json::Value* drawn_by = nullptr) {
  render::Image image;
  py::gil_scoped_release release;
  run_on_render_thread(
      [&](figures::FigureRenderer& r) {
        image = r.draw(figure, width, height);
        if (drawn_by) *drawn_by = r.renderer_numbers();
      },
      width, height);
  return image;
}

py::tuple figure(const std::string& name, py::handle size, py::handle config) {
  const figures::FigureEntry& entry = entry_named(name);
  const auto [width, height] = read_size(size, 32, 8192);
  json::Value document;
  std::string source;
  if (config.is_none()) {
    source = (figures::default_figure_dir() / (name + ".json")).string();
    document = figures::load_figure_config(figures::default_figure_dir(), name);
  } else {
    source = "<config>";
    document = from_python(config, "config", source);
    figures::check_figure_config(document, name, source);
  }
  figures::Figure fig;
  {
    py::gil_scoped_release release;
    fig = build(entry, document, source);
  }
  json::Value drawn_by;
  const render::Image image = draw_figure(fig, width, height, &drawn_by);
  fig.numbers.set("renderer", std::move(drawn_by));
  return py::make_tuple(to_array(image), to_python(fig.numbers));
}

py::array_t<std::uint8_t> render_scene(py::handle scene, py::handle size) {
  const json::Value document = from_python(scene, "scene", "<scene>");
  const json::Value* kind = document.is_object() ? document.find("kind") : nullptr;
  if (kind && kind->is_string() && kind->as_string() == "figure") {
    const std::string name = document["figure"].string();
    const figures::FigureEntry& entry = entry_named(name);
    figures::check_figure_config(document, name, "<scene>");
    const auto [width, height] = size.is_none() ? std::pair{1024, 1024} : read_size(size, 32, 8192);
    figures::Figure fig;
    {
      py::gil_scoped_release release;
      fig = build(entry, document, "<scene>");
    }
    return to_array(draw_figure(fig, width, height));
  }
  scenes::SceneFile file;
  {
    py::gil_scoped_release release;
    file = scenes::build_scene(document);
  }
  const auto [width, height] =
      size.is_none() ? std::pair{file.size.width, file.size.height} : read_size(size, 1, 8192);
  render::Image image;
  {
    py::gil_scoped_release release;
    run_on_render_thread([&](figures::FigureRenderer& r) { image = r.draw_scene(file.scene, width, height); },
                         width, height);
  }
  return to_array(image);
}

}  // namespace

void bind_figures(py::module_& m) {
  m.def("figure", &figure, "name"_a, py::kw_only(), "size"_a = py::make_tuple(1024, 1024),
        "config"_a = py::none(),
        R"doc(A figure of the paper, drawn headlessly: (image, numbers).

name: "fig1a" ... "fig9" (riemlab.figures() lists them). size: (width, height) in pixels, each in
[32, 8192], at most 4096 x 4096 in all. config: the figure's scene file content (a dict or JSON
text) in place of assets/figures/NAME.json. Returns the picture as a (height, width, 4) uint8
array (RGBA, top row first) and the numbers the picture shows as a dict: the same pixels and
numbers as `riemlab figures --size WxH` writes into NAME.png and NAME.json.)doc");
  m.def("render", &render_scene, "scene"_a, py::kw_only(), "size"_a = py::none(),
        R"doc(Any scene file content (docs/scene-format.md), as a dict or JSON text, drawn headlessly.

Returns a (height, width, 4) uint8 array: the pixels `riemlab render SCENE.json --size WxH` writes.
size defaults to the scene's "size" (or 1024 x 1024). A figure scene ("kind": "figure") is drawn
as riemlab.figure draws it. Raises SceneError, JsonError or ParseError naming the member at fault.)doc");
  m.def(
      "figures",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const figures::FigureEntry& f : figures::registry())
          out.emplace_back(std::string(f.name), std::string(f.caption));
        return out;
      },
      "Every figure riemlab.figure draws: a list of (name, caption), in the paper's order.");

  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    py::gil_scoped_release release;
    stop_render_thread();
  }));
}

}  // namespace riemlab::python
