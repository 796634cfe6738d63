#include "reports/front_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/json_numbers.hpp"
#include "reports/gnuplot.hpp"
#include "support/atomic_file.hpp"
#include "support/csv.hpp"

namespace auvtune {

namespace {

// gnuplot string literal in single quotes.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// "set logscale x" and a range around [lo, hi] with a margin, or a linear range when a value
// is not positive.
std::string axis(const char* name, const Range& r) {
  std::ostringstream s;
  if (!(r.lo <= r.hi)) return "";
  if (r.lo > 0.0) {
    s << "set logscale " << name << "\nset " << name << "range [" << format_double(r.lo / 1.6) << ":"
      << format_double(r.hi * 1.6) << "]\n";
  } else {
    const double pad = 0.05 * (r.hi - r.lo) + 1e-12;
    s << "set " << name << "range [" << format_double(r.lo - pad) << ":" << format_double(r.hi + pad) << "]\n";
  }
  return s.str();
}

}  // namespace

bool plot_front(const std::filesystem::path& dir) {
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  const std::vector<std::string> names = summary.at("objectives").at("names").get<std::vector<std::string>>();
  const std::vector<std::string> labels = summary.at("objectives").at("labels").get<std::vector<std::string>>();
  const CsvTable front = CsvTable::read(dir / "front.csv");
  const CsvTable marks = CsvTable::read(dir / "marks.csv");
  const double rx = number_of(summary.at("reference").at("point").at(names[0]));
  const double ry = number_of(summary.at("reference").at("point").at(names[1]));

  // The view: the front, the marks and the reference point (far-off evaluations, such as the
  // penalties of diverged rollouts, stay outside).
  Range x, y;
  for (std::size_t i = 0; i < front.size(); ++i) {
    x.add(front.number(i, names[0]));
    y.add(front.number(i, names[1]));
  }
  for (std::size_t i = 0; i < marks.size(); ++i) {
    x.add(marks.number(i, names[0]));
    y.add(marks.number(i, names[1]));
  }
  x.add(rx);
  y.add(ry);

  const std::string title = summary.at("controller").get<std::string>() + " tuned by " +
                            summary.at("tuner").get<std::string>() + ": non-dominated set after " +
                            std::to_string(summary.at("evaluations_used").get<int>()) + " evaluations (seed " +
                            std::to_string(summary.at("seed").get<std::uint64_t>()) + "), hypervolume " +
                            format_significant(number_of(summary.at("hypervolume")), 4);
  const int n0 = 2 + 1;  // trace.csv: eval, wall_time_s, then the two values
  std::ostringstream p;
  p << "set termoption noenhanced\nset title " << quoted(title) << "\nset xlabel " << quoted(labels[0])
    << "\nset ylabel " << quoted(labels[1]) << "\nset grid\nset key outside right top box spacing 1.15\n"
    << axis("x", x) << axis("y", y) << "set arrow from first " << format_double(rx) << ", graph 0 to first "
    << format_double(rx) << ", first " << format_double(ry) << " nohead dt 2 lc rgb '#555555'\n"
    << "set arrow from graph 0, first " << format_double(ry) << " to first " << format_double(rx) << ", first "
    << format_double(ry) << " nohead dt 2 lc rgb '#555555'\n"
    << "$reference << EOD\n" << format_double(rx) << "," << format_double(ry) << "\nEOD\n"
    << "plot 'trace.csv' skip 1 using " << n0 << ":" << n0 + 1
    << " with points pt 7 ps 0.35 lc rgb '#c0c0c0' title 'every evaluation', \\\n"
    << "  'front.csv' skip 1 using 2:3 with linespoints pt 7 ps 0.8 lw 1.5 lc rgb '#1f5fa8' title "
    << quoted("non-dominated set (" + std::to_string(front.size()) + " points)") << ", \\\n"
    << "  $reference using 1:2 with points pt 3 ps 2 lw 2 lc rgb '#555555' title "
       "'hypervolume reference point (box dashed)'";
  const char* colours[] = {"#d62728", "#ff7f0e", "#2ca02c", "#9467bd"};
  const int point_types[] = {5, 7, 9, 11};
  for (std::size_t i = 0; i < marks.size(); ++i) {
    std::string label = marks.cell(i, "label");
    if (marks.cell(i, "dominated_by_front") == "1") label += ", dominated by the front";
    p << ", \\\n  'marks.csv' skip 1 every ::" << i << "::" << i << " using 4:5 with points pt "
      << point_types[i % 4] << " ps 2.2 lc rgb '" << colours[i % 4] << "' title " << quoted(label);
  }
  p << "\n";
  bool ok = render_png(dir / "front.png", p.str(), 1280, 700);

  std::ostringstream h;
  const double marks_hv = number_of(summary.at("marks_hypervolume"));
  const double top = std::max(marks_hv, number_of(summary.at("hypervolume")));
  const double y_max = top > 0.0 ? 1.15 * top : 1.0;
  h << "set termoption noenhanced\nset title " << quoted("hypervolume of the non-dominated set of everything evaluated")
    << "\nset xlabel 'evaluations'\nset ylabel "
    << quoted("hypervolume (objectives divided by paper-smc's values; dimensionless)")
    << "\nset grid\nset key inside right bottom box opaque\nset yrange [0:" << format_double(y_max) << "]\n"
    << "plot 'hypervolume.csv' skip 1 using 1:2 with linespoints pt 7 ps 0.6 lw 1.5 lc rgb '#1f5fa8' title "
    << quoted(summary.at("tuner").get<std::string>() + " (per generation)") << ", \\\n  "
    << format_double(marks_hv) << " with lines dt 2 lw 1.5 lc rgb '#d62728' title "
    << quoted("the paper's four controllers as one set") << "\n";
  ok = render_png(dir / "hypervolume.png", h.str(), 900, 560) && ok;
  return ok;
}

}  // namespace auvtune
