#include "scenes/figures/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "scenes/figures/canvas.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"

namespace riemlab::figures {
namespace {

// The table is about the paper's claim: a figure beyond the paper (FigureEntry::beyond_paper)
// contributes no rows; its iterations are in its own numbers.
std::span<const ConvergenceRecord> of_the_paper(const Figure& f) {
  const FigureEntry* entry = find_figure(f.name);
  if (entry && entry->beyond_paper) return {};
  return f.convergence;
}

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
    for (const ConvergenceRecord& r : of_the_paper(f)) {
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

namespace {

// The table's columns and text sizes, design pixels.
constexpr double kWidth = 1600.0;
constexpr float kText = 20.0f, kFootnote = 22.0f;
constexpr double c_figure = 24, c_operation = 104, c_what = 244, c_runs = 880, c_axis0 = 930,
                 c_axis1 = 1290, c_within = 1312, c_loose = 1440, c_note = 1548;

struct Row {
  std::string figure;
  const ConvergenceRecord* record;
  IterationSummary summary;
  std::vector<std::string> what;  // the description, wrapped
  std::string mark;               // its footnote's mark, "" without one
  double y = 0.0, height = 0.0;
};

// Where everything goes: the rows, their footnotes (one per distinct note, marked a, b, c, ... in
// the rows' order), the logarithmic axis, and the picture's height (at least 1024).
struct Table {
  std::vector<Row> rows;
  std::vector<std::string> notes;
  std::vector<std::vector<std::string>> footnote_lines;
  int axis_top = 10;  // a round number above the most iterations
  double y0 = 0, body_top = 0, body_bottom = 0, footnotes_top = 0, height = 0;
  double ax(double i) const {
    return c_axis0 + std::log(std::max(i, 1.0)) / std::log(static_cast<double>(axis_top)) * (c_axis1 - c_axis0);
  }
};

Table lay_out(std::span<const Figure> figures) {
  Table t;
  int top = 10;
  for (const Figure& f : figures)
    for (const ConvergenceRecord& r : of_the_paper(f)) {
      t.rows.push_back({f.name, &r, summarize(r), {}, "", 0.0, 0.0});
      top = std::max(top, t.rows.back().summary.most);
    }
  for (int a : {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 100000})
    if (a >= top) {
      t.axis_top = a;
      break;
    }
  for (Row& r : t.rows) {
    r.what = style::wrap(r.record->what, c_runs - 50 - c_what, kText);
    if (r.record->note.empty()) continue;
    auto same = std::find(t.notes.begin(), t.notes.end(), r.record->note);
    if (same == t.notes.end()) same = t.notes.insert(t.notes.end(), r.record->note);
    r.mark = std::string(1, static_cast<char>('a' + std::min<std::ptrdiff_t>(same - t.notes.begin(), 25)));
  }
  t.y0 = style::kTitleBottom + style::kHeadingPitch + 56;  // the column names' bottom
  t.body_top = t.y0 + 14;
  double y = t.body_top;
  for (Row& r : t.rows) {
    r.height = 44.0 + 26.0 * static_cast<double>(std::max<std::size_t>(r.what.size(), 1) - 1);
    r.y = y + 0.5 * r.height;
    y += r.height;
  }
  t.body_bottom = y;
  double footnotes_height = 0.0;
  for (const std::string& note : t.notes) {
    t.footnote_lines.push_back(style::wrap(note, kWidth - 2 * 24 - 40, kFootnote));
    footnotes_height += 29.0 * static_cast<double>(t.footnote_lines.back().size()) + 8.0;
  }
  t.footnotes_top = t.body_bottom + 76;
  t.height = std::max(Canvas::kSize, std::ceil(t.footnotes_top + footnotes_height + 24.0));
  return t;
}

// The title, the heading, the column names, the shaded 2-5 band and the axis's grid.
void draw_frame(Canvas& canvas, const Table& t) {
  const render::Color gray = style::kSecondaryInk;
  render::Scene& scene = canvas.scene();
  style::add_title(scene, std::string("The convergence of the figures' iterative operations (Sec. II-B: \u201ctypically ") +
                              style::range(2, 5) + " iterations\u201d)");
  style::add_heading(scene, "Gauss-Newton iterations to |Δ| < 10⁻¹⁰ (the confirming last step counted; EM: M steps); "
                            "shaded: " + style::range(2, 5) + "; the column “to 10⁻⁶”: iterations to |Δ| < 10⁻⁶");
  const double y0 = t.y0;
  canvas.text("figure", c_figure, y0, kText, gray, 0.0, 1.0);
  canvas.text("operation", c_operation, y0, kText, gray, 0.0, 1.0);
  canvas.text("what", c_what, y0, kText, gray, 0.0, 1.0);
  canvas.text("runs", c_runs, y0, kText, gray, 1.0, 1.0);
  canvas.text("iterations: least, median (dot), most", 0.5 * (c_axis0 + c_axis1), y0, kText, gray, 0.5, 1.0);
  canvas.text("in " + style::range(2, 5), c_within, y0, kText, gray, 0.0, 1.0);
  canvas.text("to 10⁻⁶", c_loose, y0, kText, gray, 0.0, 1.0);
  canvas.text("note", c_note, y0, kText, gray, 0.5, 1.0);
  canvas.rectangle(t.ax(kPaperLowIterations), t.body_top, t.ax(kPaperHighIterations), t.body_bottom,
                   render::rgba(0.85f, 0.93f, 0.85f));
  for (int decade = 1; decade <= t.axis_top; decade *= 10)
    for (int m : {1, 2, 5}) {
      const int i = decade * m;
      if (i > t.axis_top) break;
      canvas.line({{t.ax(i), t.body_top}, {t.ax(i), t.body_bottom}}, palette::light_gray, 1.0f, 1);
      canvas.text(std::to_string(i), t.ax(i), t.body_bottom + 8, style::kSmallestText, gray, 0.5, 0.0);
    }
  canvas.text("(logarithmic)", c_axis1, t.body_bottom + 34, style::kSmallestText, gray, 1.0, 0.0);
  if (t.rows.empty())
    canvas.text("(no iterative operation in these figures)", c_what, t.body_top + 20, kText, gray);
}

// Row k of the table (every other one shaded); its place in the layout JSON.
json::Value draw_row(Canvas& canvas, const Table& t, std::size_t k) {
  const render::Color ink = palette::black;
  const Row& r = t.rows[k];
  const double y = r.y;
  if (k % 2 == 1)
    canvas.rectangle(c_figure - 8, y - 0.5 * r.height, c_axis0 - 10, y + 0.5 * r.height, render::rgba(0.96f, 0.96f, 0.97f));
  canvas.text(r.figure, c_figure, y, kText, ink);
  canvas.text(r.record->operation, c_operation, y, kText, ink);
  const double first_line = y - 13.0 * static_cast<double>(r.what.size() - 1);
  for (std::size_t l = 0; l < r.what.size(); ++l)
    canvas.text(r.what[l], c_what, first_line + 26.0 * static_cast<double>(l), kText, ink);
  canvas.text(std::to_string(r.summary.runs), c_runs, y, kText, ink, 1.0, 0.5);
  if (r.summary.runs > 0) {
    const bool all_within = r.summary.within == r.summary.runs;
    const render::Color c = all_within ? palette::green : palette::red;
    canvas.line({{t.ax(r.summary.least), y}, {t.ax(r.summary.most), y}}, c, 5.0f, 2);
    canvas.marker(t.ax(r.summary.median), y, c, 13.0f, render::MarkerShape::disc, 3);
    std::string within = std::to_string(r.summary.within) + "/" + std::to_string(r.summary.runs);
    if (r.summary.converged < r.summary.runs)
      within += ", " + std::to_string(r.summary.runs - r.summary.converged) + " not converged";
    canvas.text(within, c_within, y, kText, all_within ? ink : palette::red);
    if (r.summary.loose_runs > 0) {
      const std::string loose = r.summary.loose_most != r.summary.loose_least
                                    ? style::range(r.summary.loose_least, r.summary.loose_most)
                                    : std::to_string(r.summary.loose_least);
      canvas.text(loose, c_loose, y, kText, r.summary.loose_within == r.summary.loose_runs ? ink : palette::red);
    }
  }
  if (!r.mark.empty()) canvas.text(r.mark, c_note, y, kText, ink, 0.5, 0.5);
  json::Value e;
  e.set("figure", r.figure);
  e.set("operation", r.record->operation);
  e.set("mark", r.mark);
  e.set("centre_y", y);
  return e;
}

// The footnotes under the axis: the mark, then the text, its lines aligned.
json::Value draw_footnotes(Canvas& canvas, const Table& t) {
  double ny = t.footnotes_top;
  json::Value footnotes;
  for (std::size_t i = 0; i < t.notes.size(); ++i) {
    const std::string mark(1, static_cast<char>('a' + std::min<std::size_t>(i, 25)));
    canvas.text(mark, 24, ny, kFootnote, palette::black, 0.0, 0.0);
    for (const std::string& line : t.footnote_lines[i]) {
      canvas.text(line, 64, ny, kFootnote, style::kSecondaryInk, 0.0, 0.0);
      ny += 29;
    }
    ny += 8;
    json::Value f;
    f.set("mark", mark);
    f.set("text", t.notes[i]);
    footnotes.push_back(std::move(f));
  }
  return footnotes;
}

json::Value array_or_empty(json::Value v) {
  return v.is_null() ? json::Value(json::Value::Array{}) : std::move(v);
}

}  // namespace

Figure convergence_figure(std::span<const Figure> figures) {
  const Table t = lay_out(figures);
  Canvas canvas(kWidth, t.height);
  draw_frame(canvas, t);
  json::Value row_layout;
  for (std::size_t k = 0; k < t.rows.size(); ++k) row_layout.push_back(draw_row(canvas, t, k));
  json::Value footnotes = draw_footnotes(canvas, t);

  FigureHeader header;
  header.name = "convergence";
  Figure fig = make_figure(header, canvas.take(),
                           "The iterations of every iterative operation of the figures, against the "
                           "paper's \"typically 2-5 iterations\" (Sec. II-B).");
  fig.design_height = t.height;
  fig.aspect = kWidth / t.height;
  json::Value numbers = convergence_json(figures);
  for (const auto& [key, value] : numbers.as_object()) fig.numbers.set(key, value);
  json::Value layout;
  layout.set("width", kWidth);
  layout.set("height", t.height);
  layout.set("rows", array_or_empty(std::move(row_layout)));
  layout.set("footnotes", array_or_empty(std::move(footnotes)));
  fig.numbers.set("layout_design_pixels", std::move(layout));
  return fig;
}

}  // namespace riemlab::figures
