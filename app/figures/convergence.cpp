#include "app/figures/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "app/figures/canvas.hpp"
#include "app/figures/panel.hpp"
#include "app/figures/sphere_drawing.hpp"

namespace riemlab::figures {
namespace {

// Splits `text` into lines of at most about `width` design pixels at `size`.
std::vector<std::string> wrapped(const std::string& text, double width, double size) {
  std::vector<std::string> lines;
  std::string line, word;
  const auto flush_word = [&]() {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(candidate, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ') flush_word();
    else word += c;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

namespace {
struct Counts {
  int least = 0, most = 0, within = 0;
  double median = 0.0;
};
Counts counts(std::vector<int> sorted) {
  Counts c;
  if (sorted.empty()) return c;
  std::sort(sorted.begin(), sorted.end());
  c.least = sorted.front();
  c.most = sorted.back();
  const std::size_t n = sorted.size();
  c.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  for (int i : sorted) c.within += i >= kPaperLowIterations && i <= kPaperHighIterations;
  return c;
}
}  // namespace

IterationSummary summarize(const ConvergenceRecord& r) {
  IterationSummary s;
  s.runs = static_cast<int>(r.iterations.size());
  s.converged = r.converged;
  const Counts all = counts(r.iterations), loose = counts(r.iterations_to_loose);
  s.least = all.least;
  s.most = all.most;
  s.median = all.median;
  s.within = all.within;
  s.loose_runs = static_cast<int>(r.iterations_to_loose.size());
  s.loose_least = loose.least;
  s.loose_most = loose.most;
  s.loose_median = loose.median;
  s.loose_within = loose.within;
  return s;
}

json::Value convergence_json(std::span<const Figure> figures) {
  json::Value out;
  out.set("claim", "Sec. II-B: \"We observed fast convergence in our experiments for MLE, Conditioning, "
                   "Product, and GMR (typically 2-5 iterations).\"");
  out.set("counting", "Gauss-Newton iterations as the engine counts them (engine/gaussian/gauss_newton.hpp): "
                      "every step, the last one's |Delta| below the tolerance 1e-10, so an estimate reached "
                      "in one step counts 2; EM: M steps until the average log-likelihood changes by less "
                      "than 1e-5 (engine/mixture/em.hpp)");
  json::Value rows;
  for (const Figure& f : figures)
    for (const ConvergenceRecord& r : f.convergence) {
      const IterationSummary s = summarize(r);
      json::Value row;
      row.set("figure", f.name);
      row.set("operation", r.operation);
      row.set("what", r.what);
      row.set("runs", s.runs);
      row.set("converged", s.converged);
      json::Value it;
      it.set("least", s.least);
      it.set("median", s.median);
      it.set("most", s.most);
      std::map<int, int> histogram;
      for (int i : r.iterations) ++histogram[i];
      json::Value h;
      for (const auto& [iterations, count] : histogram) {
        json::Value e;
        e.set("iterations", iterations);
        e.set("runs", count);
        h.push_back(std::move(e));
      }
      it.set("histogram", std::move(h));
      row.set("iterations", std::move(it));
      row.set("within_2_to_5", s.within);
      row.set("all_within_2_to_5", s.runs > 0 && s.within == s.runs);
      if (s.loose_runs > 0) {
        json::Value loose;
        loose.set("least", s.loose_least);
        loose.set("median", s.loose_median);
        loose.set("most", s.loose_most);
        loose.set("within_2_to_5", s.loose_within);
        row.set("iterations_to_1e-6", std::move(loose));
      }
      row.set("note", r.note);
      rows.push_back(std::move(row));
    }
  out.set("rows", rows.is_null() ? json::Value(json::Value::Array{}) : std::move(rows));
  return out;
}

Figure convergence_figure(std::span<const Figure> figures) {
  struct Row {
    std::string figure;
    const ConvergenceRecord* record;
    IterationSummary summary;
  };
  std::vector<Row> rows;
  int top = 10;
  for (const Figure& f : figures)
    for (const ConvergenceRecord& r : f.convergence) {
      rows.push_back({f.name, &r, summarize(r)});
      top = std::max(top, rows.back().summary.most);
    }
  // A logarithmic axis from 1 to a round number above the most iterations.
  int axis_top = 10;
  for (int t : {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 100000})
    if (t >= top) {
      axis_top = t;
      break;
    }

  constexpr double width = 1600.0;
  Canvas canvas(width);
  const render::Color ink = palette::black, gray = palette::gray;
  canvas.text("The convergence of the figures' iterative operations (Sec. II-B: \"typically 2-5 iterations\")",
              24, 42, 28.0f, ink, 0.0, 1.0);
  canvas.text("Gauss-Newton iterations to |Δ| < 1e-10 (the confirming last step counted; EM: M steps); shaded: 2-5; "
              "last column: iterations to |Δ| < 1e-6",
              24, 76, 19.0f, gray, 0.0, 1.0);

  // Columns.
  constexpr double c_figure = 24, c_operation = 110, c_what = 250, c_runs = 830, c_axis0 = 920, c_axis1 = 1300,
                   c_within = 1320, c_loose = 1480;
  const double y0 = 130, row_h = std::min(44.0, 600.0 / std::max<std::size_t>(rows.size(), 1));
  const auto ax = [&](double i) {
    return c_axis0 + std::log(std::max(i, 1.0)) / std::log(static_cast<double>(axis_top)) * (c_axis1 - c_axis0);
  };
  canvas.text("figure", c_figure, y0, 19.0f, gray, 0.0, 1.0);
  canvas.text("operation", c_operation, y0, 19.0f, gray, 0.0, 1.0);
  canvas.text("what", c_what, y0, 19.0f, gray, 0.0, 1.0);
  canvas.text("runs", c_runs + 60, y0, 19.0f, gray, 1.0, 1.0);
  canvas.text("iterations: least, median (dot), most", 0.5 * (c_axis0 + c_axis1), y0, 19.0f, gray, 0.5, 1.0);
  canvas.text("in 2-5", c_within, y0, 19.0f, gray, 0.0, 1.0);
  canvas.text("to 1e-6", c_loose, y0, 19.0f, gray, 0.0, 1.0);
  const double body_top = y0 + 14, body_bottom = body_top + row_h * static_cast<double>(rows.size());
  canvas.rectangle(ax(kPaperLowIterations), body_top, ax(kPaperHighIterations), body_bottom,
                   render::rgba(0.85f, 0.93f, 0.85f));
  for (int decade = 1; decade <= axis_top; decade *= 10)
    for (int m : {1, 2, 5}) {
      const int i = decade * m;
      if (i > axis_top) break;
      canvas.line({{ax(i), body_top}, {ax(i), body_bottom}}, palette::light_gray, 1.0f, 1);
      canvas.text(std::to_string(i), ax(i), body_bottom + 8, 17.0f, gray, 0.5, 0.0);
    }
  canvas.text("(logarithmic)", c_axis1, body_bottom + 30, 15.0f, gray, 1.0, 0.0);
  std::vector<std::string> notes;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const double y = body_top + row_h * (static_cast<double>(k) + 0.5);
    if (k % 2 == 1)
      canvas.rectangle(c_figure - 8, y - 0.5 * row_h, c_axis0 - 10, y + 0.5 * row_h, render::rgba(0.96f, 0.96f, 0.97f));
    canvas.text(r.figure, c_figure, y, 19.0f, ink);
    canvas.text(r.record->operation, c_operation, y, 19.0f, ink);
    std::string what = r.record->what;
    if (text_width(what, 17.0) > c_runs - c_what - 20) {
      while (!what.empty() && text_width(what + "…", 17.0) > c_runs - c_what - 20) what.pop_back();
      what += "…";
    }
    canvas.text(what, c_what, y, 17.0f, ink);
    canvas.text(std::to_string(r.summary.runs), c_runs + 60, y, 19.0f, ink, 1.0, 0.5);
    if (r.summary.runs > 0) {
      const bool all_within = r.summary.within == r.summary.runs;
      const render::Color c = all_within ? palette::green : palette::red;
      canvas.line({{ax(r.summary.least), y}, {ax(r.summary.most), y}}, c, 5.0f, 2);
      canvas.marker(ax(r.summary.median), y, c, 13.0f, render::MarkerShape::disc, 3);
      std::string within = std::to_string(r.summary.within) + "/" + std::to_string(r.summary.runs);
      if (!r.record->note.empty()) {
        auto same = std::find(notes.begin(), notes.end(), r.record->note);
        if (same == notes.end()) same = notes.insert(notes.end(), r.record->note);
        within += " (";
        within += std::to_string(same - notes.begin() + 1);
        within += ")";
      }
      if (r.summary.converged < r.summary.runs)
        within += ", " + std::to_string(r.summary.runs - r.summary.converged) + " not converged";
      canvas.text(within, c_within, y, 18.0f, all_within ? ink : palette::red);
      if (r.summary.loose_runs > 0) {
        std::string loose = std::to_string(r.summary.loose_least);
        if (r.summary.loose_most != r.summary.loose_least) {
          loose += "-";
          loose += std::to_string(r.summary.loose_most);
        }
        canvas.text(loose, c_loose, y, 18.0f, r.summary.loose_within == r.summary.loose_runs ? ink : palette::red);
      }
    }
  }
  if (rows.empty()) canvas.text("(no iterative operation in these figures)", c_what, body_top + 20, 19.0f, gray);
  double ny = body_bottom + 60;
  for (std::size_t i = 0; i < notes.size(); ++i) {
    std::string note = "(";
    note += std::to_string(i + 1);
    note += ") ";
    note += notes[i];
    const std::vector<std::string> lines = wrapped(note, width - 60, 17.0);
    for (const std::string& line : lines) {
      if (ny > 1000) break;
      canvas.text(line, 24, ny, 17.0f, gray);
      ny += 24;
    }
    ny += 4;
  }

  json::Value config;
  config.set("figure", "convergence");
  Figure fig = make_figure(config, canvas.take(),
                           "The iterations of every iterative operation of the figures, against the "
                           "paper's \"typically 2-5 iterations\" (Sec. II-B).");
  fig.aspect = width / Canvas::kSize;
  json::Value numbers = convergence_json(figures);
  for (const auto& [key, value] : numbers.as_object()) fig.numbers.set(key, value);
  return fig;
}

}  // namespace riemlab::figures
