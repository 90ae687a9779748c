// Report section of noise-arc-sweep: accuracy relative to KCR over noise × arc span × N.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "gnuplot.hpp"
#include "sections.hpp"

namespace arcid::reports {
namespace {

// The breakdown rule stated in the experiment's manifest: median q more than twice the
// efficient value, or more than 5 % failures.
bool broken(const Table& s, std::size_t r) {
  return s.number(r, "q_median_ratio") > 2.0 || s.number(r, "failure_rate") > 0.05;
}

}  // namespace

void render_noise_arc_sweep(const SectionContext& ctx) {
  const Table s = Table::read(ctx.dir / "summary.csv");
  const auto methods = s.distinct("method");
  std::set<double> counts;
  for (std::size_t r = 0; r < s.rows(); ++r) counts.insert(s.number(r, "n_points"));
  ctx.doc.paragraph(
      "Heat maps: log10 of median q / 2.366 (0 = as accurate as the KCR bound allows; 0.3 = twice "
      "the efficient error in the Mahalanobis sense) over arc span and σ/R. A cell 'breaks "
      "down' when median q / 2.366 > 2 or more than 5 % of the fits fail.");
  std::vector<double> spans, sigmas;
  for (std::size_t r = 0; r < s.rows(); ++r) {
    for (auto [column, list] : {std::pair{"arc_deg", &spans}, std::pair{"sigma_over_r", &sigmas}}) {
      const double v = s.number(r, column);
      if (std::find(list->begin(), list->end(), v) == list->end()) list->push_back(v);
    }
  }
  std::sort(spans.begin(), spans.end());
  std::sort(sigmas.begin(), sigmas.end());
  const auto position = [](const std::vector<double>& list, double v) {
    return std::find(list.begin(), list.end(), v) - list.begin();
  };
  const auto tics = [](const std::vector<double>& list) {
    std::string out = "(";
    for (std::size_t i = 0; i < list.size(); ++i) {
      out += (i ? ", \"" : "\"") + fmt(list[i]) + "\" " + std::to_string(i);
    }
    return out + ")";
  };
  for (const double n : counts) {
    const std::string stem = "noise_arc_sweep_n" + fmt(n);
    std::ostringstream data;
    for (const auto& m : methods) {
      for (const auto r : s.where("method", m)) {
        if (s.number(r, "n_points") != n) continue;
        data << position(spans, s.number(r, "arc_deg")) << ' '
             << position(sigmas, s.number(r, "sigma_over_r")) << ' '
             << std::log10(s.number(r, "q_median_ratio")) << '\n';
      }
      data << "\n\n";
    }
    const int cols = 4;
    const int rows = (static_cast<int>(methods.size()) + cols - 1) / cols;
    std::ostringstream body;
    body << "set multiplot layout " << rows << "," << cols
         << "\nset cbrange [-0.5:2]\nset palette defined (-0.5 '#2166ac', 0 '#f7f7f7', 0.3 "
            "'#fddbc7', 2 '#b2182b')\nunset key\nset xlabel 'arc (deg)' font ',8'\n"
         << "set ylabel 'σ/R' font ',8'\nset tics font ',7'\nset xtics " << tics(spans)
         << "\nset ytics " << tics(sigmas) << "\nset xrange [-0.5:" << spans.size() - 0.5
         << "]\nset yrange [-0.5:" << sigmas.size() - 0.5 << "]\nunset colorbox\n";
    for (std::size_t b = 0; b < methods.size(); ++b) {
      if (b + 1 == methods.size()) body << "set colorbox\n";
      body << "set title '" << methods[b] << "' font ',9'\nplot '" << stem << ".dat' index " << b
           << " using 1:2:3 with image\n";
    }
    body << "unset multiplot\n";
    if (render_figure(ctx.figures, stem, data.str(), body.str(), 1200, 300 * rows)) {
      ctx.doc.figure(stem, "log10(median q / 2.366) per method, N = " + fmt(n) +
                               " (white: as accurate as KCR allows; red: worse; colour scale "
                               "-0.5..2).");
    }
  }
  // Error against σ on the dissertation's 60° arc, with the KCR line.
  std::map<std::string, double> kcr;
  if (std::filesystem::exists(ctx.dir / "kcr.csv")) {
    const Table k = Table::read(ctx.dir / "kcr.csv");
    for (std::size_t r = 0; r < k.rows(); ++r)
      kcr[k.at(r, "scenario")] = k.number(r, "kcr_rms_center");
  }
  const double n0 = *counts.begin();
  std::ostringstream data;
  std::ostringstream plot;
  plot << "set logscale xy\nset xlabel 'σ/R'\nset ylabel 'median centre error / R'\n"
       << "set key left top font ',9'\nset grid\nplot ";
  int block = 0;
  for (const auto& m : methods) {
    for (const auto r : s.where("method", m)) {
      if (s.number(r, "n_points") == n0 && s.number(r, "arc_deg") == 60.0) {
        data << s.number(r, "sigma_over_r") << ' ' << s.number(r, "median_center_error") << '\n';
      }
    }
    data << "\n\n";
    plot << (block ? ", " : "") << "'noise_arc_sweep_sigma.dat' index " << block
         << " using 1:2 with linespoints title '" << m << "'";
    ++block;
  }
  for (std::size_t r = 0; r < s.rows(); ++r) {
    if (s.at(r, "method") == methods.front() && s.number(r, "n_points") == n0 &&
        s.number(r, "arc_deg") == 60.0 && kcr.count(s.at(r, "scenario"))) {
      data << s.number(r, "sigma_over_r") << ' ' << kcr[s.at(r, "scenario")] << '\n';
    }
  }
  plot << ", 'noise_arc_sweep_sigma.dat' index " << block
       << " using 1:2 with lines dt 2 lw 2 lc rgb 'black' title 'KCR rms centre error'\n";
  if (render_figure(ctx.figures, "noise_arc_sweep_sigma", data.str(), plot.str())) {
    ctx.doc.figure("noise_arc_sweep_sigma",
                   "Median centre error against σ/R on the 60° arc, N = " + fmt(n0) +
                       ", with the KCR bound (rms centre error).");
  }
  std::vector<std::string> findings;
  for (const auto& m : methods) {
    int cells = 0, bad = 0;
    std::string worst;
    double worst_q = 0;
    for (const auto r : s.where("method", m)) {
      ++cells;
      if (broken(s, r)) {
        ++bad;
        if (s.number(r, "q_median_ratio") > worst_q) {
          worst_q = s.number(r, "q_median_ratio");
          worst = s.at(r, "scenario");
        }
      }
    }
    findings.push_back(
        m + ": breaks down in " + std::to_string(bad) + " of " + std::to_string(cells) + " cells" +
        (bad ? " (worst " + worst + ", median q / 2.366 = " + fmt(worst_q) + ")" : ""));
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
}

}  // namespace arcid::reports
