// riemlab.Demonstrations built from numpy arrays: the rows are written as the CSV file
// (learn::write_demonstrations_csv, numbers in the shortest form that reads back to the same
// double) and read back by the engine's reader (learn::parse_demonstrations_csv), so a set built
// in Python passes exactly the checks of a file (finite numbers, sphere points of norm 1 within
// 1e-3, normalised below that, quaternion sign flips made continuous and counted) and is what
// write_demonstrations writes and read_demonstrations reads back, bit for bit. The reader's
// errors name the demonstration and its row instead of the text's line.
#include <pybind11/stl.h>

#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "engine/errors.hpp"
#include "engine/io/csv.hpp"
#include "python/src/learn_objects.hpp"

namespace riemlab::python {
namespace {

constexpr const char* kSource = "<python>";

// A label or a column name that the CSV holds as it is: not empty, no comma, quote or line break,
// no surrounding spaces (the reader trims them), not starting with '#' (a comment line).
void check_field(const std::string& text, const std::string& what) {
  const auto refuse = [&](const char* why) {
    throw py::value_error(what + ": '" + text + "' " + why + " (it must survive a CSV file)");
  };
  if (text.empty()) refuse("is empty");
  if (text.find_first_of(",\"\r\n") != std::string::npos)
    refuse("holds a comma, a quote or a line break");
  if (text.front() == ' ' || text.front() == '\t' || text.back() == ' ' || text.back() == '\t')
    refuse("starts or ends with a space");
  if (text.front() == '#') refuse("starts with '#'");
}

std::vector<std::string> read_columns(py::handle columns, const Manifold& m) {
  if (columns.is_none()) return learn::default_columns(m);
  if (!py::isinstance<py::sequence>(columns) || py::isinstance<py::str>(columns))
    throw py::type_error("columns: expected a list of " + std::to_string(m.ambient_dim()) +
                         " names, got " + py::repr(columns).cast<std::string>());
  std::vector<std::string> out;
  for (py::handle c : py::reinterpret_borrow<py::sequence>(columns)) {
    const std::string at = "columns[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<py::str>(c))
      throw py::type_error(at + ": expected a str, got " + py::repr(c).cast<std::string>());
    out.push_back(c.cast<std::string>());
    check_field(out.back(), at);
    if (out.back() == "demo") throw py::value_error(at + ": 'demo' is the label's column");
  }
  if (static_cast<int>(out.size()) != m.ambient_dim())
    throw DimensionError("columns: " + std::to_string(out.size()) + " names for the " +
                         std::to_string(m.ambient_dim()) + " coordinates of a point of " +
                         m.key());
  return out;
}

// (label, points) pairs from a dict or a sequence of pairs.
std::vector<std::pair<py::object, py::object>> read_items(py::handle demos) {
  std::vector<std::pair<py::object, py::object>> out;
  if (py::isinstance<py::dict>(demos)) {
    for (auto [label, points] : py::reinterpret_borrow<py::dict>(demos))
      out.emplace_back(py::reinterpret_borrow<py::object>(label),
                       py::reinterpret_borrow<py::object>(points));
  } else if (py::isinstance<py::sequence>(demos) && !py::isinstance<py::str>(demos)) {
    for (py::handle item : py::reinterpret_borrow<py::sequence>(demos)) {
      const bool sequence = py::isinstance<py::sequence>(item) && !py::isinstance<py::str>(item);
      if (!sequence || py::len(item) != 2)
        throw py::type_error("demonstrations[" + std::to_string(out.size()) +
                             "]: expected a pair (label, points), got " +
                             py::repr(item).cast<std::string>());
      const auto pair = py::reinterpret_borrow<py::sequence>(item);
      out.emplace_back(pair[0], pair[1]);
    }
  } else {
    throw py::type_error("demonstrations: expected a dict {label: points} or a list of (label, "
                         "points), got " + py::repr(demos).cast<std::string>());
  }
  if (out.empty()) throw DataError("demonstrations: none given");
  if (out.size() > learn::kMaxDemonstrations)
    throw DataError("demonstrations: more than " + std::to_string(learn::kMaxDemonstrations));
  return out;
}

// The demonstration and row of sample `line` of the text (line 1 the manifold, 2 the header).
std::string place_of(const learn::DemonstrationSet& raw, std::size_t line) {
  if (line < 3) return "demonstrations";
  std::size_t sample = line - 3;
  for (const learn::Demonstration& d : raw.demos) {
    const auto n = static_cast<std::size_t>(d.points.cols());
    if (sample < n) return "demonstrations['" + d.label + "'] row " + std::to_string(sample);
    sample -= n;
  }
  return "demonstrations";
}

// The reader's verdict on the rows of `raw`, its errors placed by demonstration and row.
learn::DemonstrationSet checked(const learn::DemonstrationSet& raw) {
  std::ostringstream text;
  learn::write_demonstrations_csv(text, raw);
  try {
    learn::DemonstrationSet out =
        learn::parse_demonstrations_csv(text.str(), kSource, raw.manifold);
    for (learn::Demonstration& d : out.demos) d.lines.clear();  // lines of a text nobody sees
    return out;
  } catch (const csv::ParseError& e) {
    std::string_view message = e.what();
    const std::string prefix = e.source + ":" + std::to_string(e.line) + ": ";
    if (message.starts_with(prefix)) message.remove_prefix(prefix.size());
    throw DataError(place_of(raw, e.line) + ": " + std::string(message));
  }
}

}  // namespace

learn::DemonstrationSet demonstrations_from_python(const Manifold& m, py::handle demos,
                                                   py::handle columns) {
  learn::DemonstrationSet raw{m, read_columns(columns, m), {}, kSource};
  std::unordered_set<std::string> labels;
  std::size_t samples = 0;
  for (const auto& [label, points] : read_items(demos)) {
    if (!py::isinstance<py::str>(label))
      throw py::type_error("demonstrations: a label must be a str, got " +
                           py::repr(label).cast<std::string>());
    const std::string l = label.cast<std::string>();
    check_field(l, "demonstrations: the label");
    if (!labels.insert(l).second)
      throw py::value_error("demonstrations: the label '" + l + "' is given twice");
    const std::string at = "demonstrations['" + l + "']";
    const RowsArg x = read_rows(points, at.c_str(), m.ambient_dim(), points_of(m));
    if (x.n == 0) throw DataError(at + ": no samples");
    samples += x.n;
    if (samples > learn::kMaxSamples)
      throw DataError("demonstrations: more than " + std::to_string(learn::kMaxSamples) +
                      " samples");
    raw.demos.push_back({l, x.columns(), {}});
  }
  py::gil_scoped_release release;
  return checked(raw);
}

}  // namespace riemlab::python
