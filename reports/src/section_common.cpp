#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {

std::string fmt(double v, int significant) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string fmt_se(double v, double se) {
  if (std::isnan(se) || std::isinf(v)) return fmt(v);
  return fmt(v) + " ± " + fmt(se, 2);
}

bool boxplot_by_method(const SectionContext& ctx, const Table& trials, const std::string& scenario,
                       const std::string& metric, const std::string& stem,
                       const std::string& ylabel, bool log_scale) {
  struct Box {
    std::string label;
    std::vector<double> v;  // sorted |metric|, failures as +inf at the end
  };
  std::vector<Box> boxes;
  double top = 0.0;  // largest finite value: failures are drawn just above it
  for (const auto& m : trials.distinct("method")) {
    Box box{m, {}};
    int failures = 0;
    for (const std::size_t r : trials.where("method", m)) {
      if (trials.at(r, "scenario") != scenario) continue;
      if (trials.at(r, "failed") == "1") {
        ++failures;
        box.v.push_back(INFINITY);
        continue;
      }
      const double x = std::abs(trials.number(r, metric));
      if (std::isnan(x)) continue;
      box.v.push_back(x);
      top = std::max(top, x);
    }
    if (box.v.empty()) continue;
    std::sort(box.v.begin(), box.v.end());
    if (failures > 0) {
      box.label += "\\n" + fmt(100.0 * failures / static_cast<double>(box.v.size()), 3) +
                   " %% failed";  // %% : gnuplot tic labels are formats
    }
    boxes.push_back(std::move(box));
  }
  if (boxes.empty()) return false;
  const double ceiling = top > 0.0 ? (log_scale ? 3.0 * top : 1.1 * top) : 1.0;
  std::ostringstream data;
  std::ostringstream tics;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const auto& v = boxes[k].v;
    const auto q = [&](double p) {
      const double h = p * static_cast<double>(v.size() - 1);
      const auto lo = static_cast<std::size_t>(h);
      const auto hi = std::min(lo + 1, v.size() - 1);
      const double w = h - static_cast<double>(lo);
      const double x = std::isinf(v[hi]) && w == 0.0 ? v[lo]
                       : std::isinf(v[hi])           ? INFINITY
                                                     : v[lo] + w * (v[hi] - v[lo]);
      return std::isinf(x) ? ceiling : x;
    };
    // x, whisker low (5 %), box low (25 %), median, box high (75 %), whisker high (95 %)
    data << k + 1 << ' ' << q(0.05) << ' ' << q(0.25) << ' ' << q(0.5) << ' ' << q(0.75) << ' '
         << q(0.95) << '\n';
    tics << (k > 0 ? ", " : "") << '"' << boxes[k].label << "\" " << k + 1;
  }
  const std::size_t n = boxes.size();
  std::ostringstream body;
  body << "set style fill solid 0.35 border -1\nset boxwidth 0.6\nset grid ytics\n"
       << "set xtics (" << tics.str() << ") rotate by -35 font ',9'\nset xrange [0.3:" << n + 0.7
       << "]\nset ylabel '" << ylabel << "'\nset xlabel 'method'\n"
       << "set key top left font ',9'\nset bmargin 7\n"
       << (log_scale ? "set logscale y\n" : "") << "set yrange [*:" << ceiling * 1.05 << "]\n"
       << "plot '" << stem
       << ".dat' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#4477aa' title "
          "'box: 25–75 %, whiskers: 5–95 % of all trials',"
       << " '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb '#000000' title 'median', " << ceiling
       << " with lines dt 3 lc rgb '#aa3377' title 'failed (infinite error)'\n";
  return render_figure(ctx.figures, stem, data.str(), body.str());
}

void render_summary_table(const SectionContext& ctx, const Table& summary,
                          const std::string& caption) {
  std::vector<std::string> header{
      "scenario",           "method",           "failure rate",
      "median centre err.", "(converged only)", "median abs ΔR",
      "bias R (converged)", "median q/med χ²",  "mean q/dof (converged)",
      "mean iter."};
  const bool axis = summary.has("median_axis_angle_deg");
  if (axis) {
    header.emplace_back("median axis angle (°)");
    header.emplace_back("median axis dist.");
  }
  const auto value = [&](std::size_t r, const std::string& column) {
    return summary.has(column) ? summary.number(r, column) : NAN;
  };
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    std::vector<std::string> row{
        summary.at(r, "scenario"),
        summary.at(r, "method"),
        fmt_se(summary.number(r, "failure_rate"), value(r, "se_failure_rate")),
        fmt_se(summary.number(r, "median_center_error"),
               summary.number(r, "se_median_center_error")),
        fmt(value(r, "median_center_error_converged")),
        fmt_se(summary.number(r, "median_radius_error"),
               summary.number(r, "se_median_radius_error")),
        fmt_se(value(r, "bias_radius_converged"), value(r, "se_bias_radius_converged")),
        fmt_se(summary.number(r, "q_median_ratio"), summary.number(r, "se_q_median_ratio")),
        fmt_se(value(r, "q_mean_ratio_converged"), value(r, "se_q_mean_ratio_converged")),
        fmt(summary.number(r, "mean_iterations"))};
    if (axis) {
      row.push_back(fmt_se(summary.number(r, "median_axis_angle_deg"),
                           summary.number(r, "se_median_axis_angle_deg")));
      row.push_back(fmt_se(summary.number(r, "median_axis_distance"),
                           summary.number(r, "se_median_axis_distance")));
    }
    rows.push_back(std::move(row));
  }
  ctx.doc.table(header, rows, caption);
}

void render_generic(const SectionContext& ctx) {
  const std::string name = ctx.manifest.value("experiment", ctx.dir.filename().string());
  if (!std::filesystem::exists(ctx.dir / "summary.csv")) {
    std::string files;
    for (const auto& f : ctx.manifest.value("files", nlohmann::json::array())) {
      files += (files.empty() ? "" : ", ") + f.get<std::string>();
    }
    ctx.summary = {"Output of " + name + ": no section of this report renders it.",
                   "Its files: " + (files.empty() ? std::string("none listed") : files) + ".",
                   "Read them in " + ctx.dir.string() + "."};
    return;
  }
  const Table summary = Table::read(ctx.dir / "summary.csv");
  ctx.summary = {"Monte Carlo study " + name + " over " +
                     std::to_string(summary.distinct("scenario").size()) + " scenarios and " +
                     std::to_string(summary.distinct("method").size()) + " methods.",
                 "Medians are over all trials, a failed trial counting as an infinite error.",
                 "No dedicated renderer: the key columns only."};
  render_summary_table(ctx, summary,
                       "Summary per scenario and method (± one standard error; medians over all "
                       "trials, failures as infinite errors, unless marked converged).");
}

}  // namespace arcid::reports
