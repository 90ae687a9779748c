#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {

std::string fmt(double v, int significant) {
  if (std::isnan(v)) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string fmt_se(double v, double se) {
  if (std::isnan(se)) return fmt(v);
  return fmt(v) + " ± " + fmt(se, 2);
}

bool boxplot_by_method(const SectionContext& ctx, const Table& trials, const std::string& scenario,
                       const std::string& metric, const std::string& stem,
                       const std::string& ylabel, bool log_scale) {
  const auto methods = trials.distinct("method");
  std::ostringstream data;
  std::ostringstream tics;
  int index = 0;
  for (const auto& m : methods) {
    std::vector<double> v;
    for (const std::size_t r : trials.where("method", m)) {
      if (trials.at(r, "scenario") != scenario || trials.at(r, "failed") == "1") continue;
      const double x = trials.number(r, metric);
      if (std::isfinite(x) && (!log_scale || x > 0)) v.push_back(std::abs(x));
    }
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const auto q = [&](double p) {
      const double h = p * static_cast<double>(v.size() - 1);
      const auto lo = static_cast<std::size_t>(h);
      const auto hi = std::min(lo + 1, v.size() - 1);
      return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    ++index;
    // x, whisker low (5 %), box low (25 %), median, box high (75 %), whisker high (95 %)
    data << index << ' ' << q(0.05) << ' ' << q(0.25) << ' ' << q(0.5) << ' ' << q(0.75) << ' '
         << q(0.95) << '\n';
    tics << (index > 1 ? ", " : "") << '"' << m << "\" " << index;
  }
  if (index == 0) return false;
  std::ostringstream body;
  body << "set style fill solid 0.35 border -1\nset boxwidth 0.6\nset grid ytics\n"
       << "set xtics (" << tics.str() << ") rotate by -35\nset xrange [0.3:" << index + 0.7
       << "]\nset ylabel '" << ylabel << "'\nset key off\n"
       << (log_scale ? "set logscale y\n" : "") << "plot '" << stem
       << ".dat' using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#4477aa',"
       << " '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb '#000000'\n";
  return render_figure(ctx.figures, stem, data.str(), body.str());
}

void render_summary_table(const SectionContext& ctx, const Table& summary,
                          const std::string& caption) {
  std::vector<std::string> header{"scenario",           "method",          "failure rate",
                                  "median centre err.", "median abs ΔR",   "bias R",
                                  "mean q/dof",         "median q/med χ²", "mean iter."};
  const bool axis = summary.has("median_axis_angle_deg");
  if (axis) {
    header.emplace_back("median axis angle (°)");
    header.emplace_back("median axis dist.");
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    std::vector<std::string> row{
        summary.at(r, "scenario"),
        summary.at(r, "method"),
        fmt(summary.number(r, "failure_rate")),
        fmt_se(summary.number(r, "median_center_error"),
               summary.number(r, "se_median_center_error")),
        fmt_se(summary.number(r, "median_radius_error"),
               summary.number(r, "se_median_radius_error")),
        fmt_se(summary.number(r, "bias_radius"), summary.number(r, "se_bias_radius")),
        fmt_se(summary.number(r, "q_mean_ratio"), summary.number(r, "se_q_mean_ratio")),
        fmt_se(summary.number(r, "q_median_ratio"), summary.number(r, "se_q_median_ratio")),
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

void render_generic_study(const SectionContext& ctx) {
  render_summary_table(ctx, Table::read(ctx.dir / "summary.csv"),
                       "Summary per scenario and method (± one standard error).");
}

}  // namespace arcid::reports
