// riemlab.Demonstrations (learn::DemonstrationSet, engine/learn/demonstrations.hpp) and its CSV
// file: read_demonstrations, parse_demonstrations, write_demonstrations (docs/python.md, "Your own
// demonstrations"). The file is read and written by the engine, with its checks and messages.
#include <pybind11/stl.h>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/io/assets.hpp"
#include "engine/io/output_file.hpp"
#include "python/src/learn_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;
using Set = learn::DemonstrationSet;

PyDemonstrations wrap(Set&& set) { return {std::make_shared<const Set>(std::move(set))}; }

// A file name for Python (os.fsdecode: undecodable bytes kept as surrogates).
py::object path_object(const std::string& path) {
  return py::module_::import("os").attr("fsdecode")(py::bytes(path));
}

// (n, ambient) rows of a demonstration: in memory the engine's ambient x n column-major matrix.
py::array_t<double> points_array(const Eigen::MatrixXd& points) {
  const auto n = static_cast<std::size_t>(points.cols());
  py::array_t<double> out = new_rows(n, static_cast<int>(points.rows()), false, "points");
  if (n > 0) std::memcpy(data_of(out), points.data(), sizeof(double) * points.size());
  return out;
}

std::size_t index_of(const Set& s, py::handle key) {
  if (py::isinstance<py::str>(key)) {
    const std::string label = key.cast<std::string>();
    for (std::size_t d = 0; d < s.demos.size(); ++d)
      if (s.demos[d].label == label) return d;
    throw py::key_error("there is no demonstration '" + label + "' in " + s.source);
  }
  if (PyIndex_Check(key.ptr()) && !PyBool_Check(key.ptr())) {
    const auto n = static_cast<py::ssize_t>(s.demos.size());
    py::ssize_t i = key.cast<py::ssize_t>();
    if (i < 0) i += n;
    if (i < 0 || i >= n)
      throw py::index_error("demonstration index out of range for " + std::to_string(n));
    return static_cast<std::size_t>(i);
  }
  throw py::type_error("expected a demonstration's label (str) or index (int), got " +
                       py::repr(key).cast<std::string>());
}

py::list labels_of(const Set& s) {
  py::list out;
  for (const learn::Demonstration& d : s.demos) out.append(d.label);
  return out;
}

py::list items_of(const Set& s) {
  py::list out;
  for (const learn::Demonstration& d : s.demos)
    out.append(py::make_tuple(d.label, points_array(d.points)));
  return out;
}

// The demonstrations named by `labels`, in this set's order; the counts stay the file's.
PyDemonstrations select_demonstrations(const PyDemonstrations& self, py::handle labels) {
  const Set& s = *self.set;
  if (!py::isinstance<py::sequence>(labels) || py::isinstance<py::str>(labels))
    throw py::type_error("labels: expected a list of demonstration labels, got " +
                         py::repr(labels).cast<std::string>());
  std::vector<bool> chosen(s.demos.size(), false);
  for (py::handle l : py::reinterpret_borrow<py::sequence>(labels)) chosen[index_of(s, l)] = true;
  Set out{s.manifold, s.columns, {}, s.source, s.sign_flips, s.normalised};
  for (std::size_t d = 0; d < s.demos.size(); ++d)
    if (chosen[d]) out.demos.push_back(s.demos[d]);
  if (out.demos.empty()) throw DataError("select: no demonstrations chosen");
  return wrap(std::move(out));
}

std::vector<std::string> read_comments(py::handle comments) {
  if (!py::isinstance<py::sequence>(comments) || py::isinstance<py::str>(comments))
    throw py::type_error("comments: expected a list of str, got " +
                         py::repr(comments).cast<std::string>());
  std::vector<std::string> out;
  for (py::handle c : py::reinterpret_borrow<py::sequence>(comments)) {
    if (!py::isinstance<py::str>(c))
      throw py::type_error("comments: expected a str, got " + py::repr(c).cast<std::string>());
    out.push_back(c.cast<std::string>());
    if (out.back().find_first_of("\r\n") != std::string::npos)
      throw py::value_error("comments: a comment is one line; '" + out.back() +
                            "' holds a line break");
  }
  return out;
}

std::string csv_text(const Set& s, const std::vector<std::string>& comments) {
  std::ostringstream out;
  learn::write_demonstrations_csv(out, s, comments);
  return out.str();
}

void write_demonstrations(py::handle path, const PyDemonstrations& demos, py::handle comments) {
  const std::string file = read_path(path, "path");
  const std::vector<std::string> c = read_comments(comments);
  py::gil_scoped_release release;
  io::write_file_atomically(file, csv_text(*demos.set, c));
}

PyDemonstrations read_demonstrations(py::handle path, py::handle manifold) {
  const std::string file = read_path(path, "path");
  const std::optional<Manifold> m = read_optional_manifold(manifold, "manifold");
  py::gil_scoped_release release;
  return wrap(learn::read_demonstrations_csv(file, m));
}

PyDemonstrations parse_demonstrations(const std::string& text, py::handle manifold,
                                      const std::string& source) {
  const std::optional<Manifold> m = read_optional_manifold(manifold, "manifold");
  py::gil_scoped_release release;
  return wrap(learn::parse_demonstrations_csv(text, source, m));
}

// The assets folder riemlab ships (io::assets_dir: $RIEMLAB_ASSETS, or assets/ near the module),
// as a pathlib.Path: assets_dir() / "demos/reach.csv" is the bundled reach (docs/data-format.md).
py::object assets_folder() {
  const std::string folder = io::assets_dir().string();
  return py::module_::import("pathlib").attr("Path")(path_object(folder));
}

std::string repr_of(const Set& s) {
  return "riemlab.Demonstrations(" + s.manifold.key() + ", " + std::to_string(s.demos.size()) +
         " demonstrations, " + std::to_string(s.samples()) + " samples, from '" + s.source +
         "', " + std::to_string(s.sign_flips) + " sign flips, " + std::to_string(s.normalised) +
         " normalised)";
}

constexpr const char* kDemonstrationsDoc =
    R"doc(Demonstrations on a manifold: what riemlab.read_demonstrations reads from a CSV file (the engine's learn::DemonstrationSet).

A read-only mapping from each demonstration's label to its points, an (N, manifold.ambient_dim)
array (one sample per row, in file order; quaternions w first): d["a"], d[0], len(d), iteration
over the labels, keys(), values(), items(). all_points() stacks every sample (demonstration
order), what riemlab fit fits. manifold, columns (the coordinate columns' names), source (the
file), sign_flips (quaternions negated to make a demonstration continuous), normalised (sphere
points off unit norm by less than 1e-3, normalised).

Demonstrations(manifold, demonstrations, columns=None) builds a set from a dict {label: points}
or a list of (label, points): the rows pass exactly the checks of a file (they are written as the
CSV and read back by the engine), so write_demonstrations then read_demonstrations gives the same
numbers bit for bit.)doc";

constexpr const char* kReadDoc =
    R"doc(The demonstrations of a CSV file: a header row with a column `demo` (the label) and the manifold's coordinates in order, one row per sample.

manifold: a riemlab.Manifold or its name, or None for the file's `# manifold: NAME` first line
(given both, they must agree). Per demonstration, a quaternion that flips sign from one sample to
the next is made continuous (counted in .sign_flips); a sphere point off unit norm by more than
1e-3 is refused, below that normalised (.normalised). Raises riemlab.DataError "FILE:LINE: ..."
naming the column (a NaN, a short row, no `demo` column, a norm), riemlab.IoError (an OSError)
for a file that cannot be read, riemlab.DimensionError for an unknown manifold.)doc";

}  // namespace

void bind_demonstrations(py::module_& m) {
  using D = PyDemonstrations;
  py::class_<PyDemonstrations>(m, "Demonstrations", kDemonstrationsDoc)
      .def(py::init([](py::handle manifold, py::handle demos, py::handle columns) {
             return wrap(demonstrations_from_python(read_manifold(manifold, "manifold"), demos,
                                                    columns));
           }),
           "manifold"_a, "demonstrations"_a, "columns"_a = py::none())
      .def_property_readonly("manifold",
                             [](const PyDemonstrations& d) { return PyManifold{d.set->manifold}; })
      .def_property_readonly("columns", [](const PyDemonstrations& d) { return d.set->columns; },
                             "The coordinate columns' names, in order (without 'demo').")
      .def_property_readonly("source", [](const D& d) { return path_object(d.set->source); },
                             "The file read ('<python>' for a set built from arrays).")
      .def_property_readonly("sign_flips", [](const D& d) { return d.set->sign_flips; },
                             "Quaternions negated to make a demonstration continuous.")
      .def_property_readonly("normalised", [](const D& d) { return d.set->normalised; },
                             "Sphere points normalised (off unit norm by less than 1e-3).")
      .def_property_readonly("labels", [](const PyDemonstrations& d) { return labels_of(*d.set); })
      .def_property_readonly("samples", [](const PyDemonstrations& d) { return d.set->samples(); },
                             "Samples of all demonstrations.")
      .def("__len__", [](const PyDemonstrations& d) { return d.set->demos.size(); })
      .def("__getitem__",
           [](const PyDemonstrations& d, py::handle key) {
             return points_array(d.set->demos[index_of(*d.set, key)].points);
           }, "key"_a)
      .def("__contains__",
           [](const PyDemonstrations& d, py::handle key) {
             if (!py::isinstance<py::str>(key)) return false;
             for (const learn::Demonstration& x : d.set->demos)
               if (x.label == key.cast<std::string>()) return true;
             return false;
           }, "label"_a)
      .def("__iter__", [](const D& d) { return labels_of(*d.set).attr("__iter__")(); })
      .def("keys", [](const PyDemonstrations& d) { return labels_of(*d.set); }, "The labels.")
      .def("values", [](const PyDemonstrations& d) {
             py::list out;
             for (const learn::Demonstration& x : d.set->demos) out.append(points_array(x.points));
             return out;
           }, "Every demonstration's points.")
      .def("items", [](const PyDemonstrations& d) { return items_of(*d.set); },
           "(label, points) of every demonstration.")
      .def("all_points", [](const D& d) { return points_array(d.set->all_points()); },
           "Every sample of every demonstration, (samples, ambient_dim), in demonstration order.")
      .def("select", &select_demonstrations, "labels"_a,
           "The demonstrations with these labels, in this set's order (to hold some out of a "
           "fit); KeyError for a label not here.")
      .def("to_csv", [](const PyDemonstrations& d, py::handle comments) {
             return csv_text(*d.set, read_comments(comments));
           }, "comments"_a = py::tuple(),
           "The CSV file's text, as write_demonstrations writes it.")
      .def("__repr__", [](const PyDemonstrations& d) { return repr_of(*d.set); });
  m.def("assets_dir", &assets_folder,
        "The folder of riemlab's shipped data as a pathlib.Path (the `riemlab` program's search: "
        "$RIEMLAB_ASSETS, else assets/ beside the module or up to four folders above it, ...); "
        "demos/reach.csv and demos/reach_frames.json are a reach on R1xR3xS3. riemlab.IoError "
        "listing the places tried if none holds it.");
  m.def("read_demonstrations", &read_demonstrations, "path"_a, "manifold"_a = py::none(), kReadDoc);
  m.def("parse_demonstrations", &parse_demonstrations, "text"_a, "manifold"_a = py::none(),
        "source"_a = "<string>",
        "read_demonstrations on CSV text; `source` names it in error messages.");
  m.def("write_demonstrations", &write_demonstrations, "path"_a, "demonstrations"_a,
        "comments"_a = py::tuple(),
        "Writes a CSV file riemlab reads (`# manifold: NAME`, `# comment` lines, the header, one "
        "row per sample; every number in the shortest form that reads back to the same double), "
        "atomically (never replacing a link, a device or a folder).");
}

}  // namespace riemlab::python
