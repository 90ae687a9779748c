// Report section of noise-arc-sweep: accuracy relative to KCR over noise × arc span × N.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "findings.hpp"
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
      "Heat maps: median q / 2.366 over all trials (1 = as accurate as the KCR bound allows; 2 = "
      "twice the efficient error in the Mahalanobis sense), a failed fit counting as an infinite "
      "error, over arc span and σ/R; the colour is its log10, the number in each cell its value. "
      "A cell 'breaks down' when median q / 2.366 > 2 or more than 5 % of the fits fail.");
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
    // Per cell: x, y, log10 ratio, class (0 clean, 1 more than 5 % failed, 2 median undefined:
    // half or more failed), label.
    for (const auto& m : methods) {
      for (const auto r : s.where("method", m)) {
        if (s.number(r, "n_points") != n) continue;
        const double ratio = s.number(r, "q_median_ratio");
        const double failed = s.number(r, "failure_rate");
        const int cls = std::isfinite(ratio) ? (failed > 0.05 ? 1 : 0) : 2;
        // The colour saturates at 100 (log10 = 2); so does the label, which must fit its cell.
        const std::string label = cls == 2       ? fmt(100.0 * failed, 3) + "%\\nfail"
                                  : ratio >= 100 ? std::string(">100")
                                                 : fmt(ratio, 2);
        data << position(spans, s.number(r, "arc_deg")) << ' '
             << position(sigmas, s.number(r, "sigma_over_r")) << ' '
             << (cls == 2 ? 0.0 : std::log10(ratio)) << ' ' << cls << " \"" << label << "\"\n";
      }
      data << "\n\n";
    }
    const int cols = 4;
    const int rows = (static_cast<int>(methods.size()) + cols - 1) / cols;
    std::ostringstream body;
    body << "set multiplot layout " << rows << "," << cols
         << "\nset cbrange [-0.5:2]\nset palette defined (-0.5 '#2166ac', 0 '#f7f7f7', 0.3 "
            "'#fddbc7', 2 '#b2182b')\nunset key\nset xlabel 'arc span (°)' font ',8'\n"
         << "set ylabel 'σ/R' font ',8'\nset tics font ',7'\nset xtics " << tics(spans)
         << "\nset ytics " << tics(sigmas) << "\nset xrange [-0.5:" << spans.size() - 0.5
         << "]\nset yrange [-0.5:" << sigmas.size() - 0.5 << "]\n"
         << "set cblabel 'log10(median q / 2.366)' font ',7'\nset colorbox\n";
    for (std::size_t b = 0; b < methods.size(); ++b) {
      body << "set title '" << methods[b] << "' font ',9'\nplot '" << stem << ".dat' index " << b
           << " using 1:($4 < 2 ? $2 : NaN):(0.5):(0.5):3 with boxxyerror fs solid 1.0 noborder "
              "lc palette, '' index "
           << b
           << " using 1:($4 == 2 ? $2 : NaN):(0.5):(0.5) with boxxyerror fs solid 1.0 noborder "
              "lc rgb '#8c8c8c', '' index "
           << b
           << " using 1:($4 == 1 ? $2 : NaN):(0.5):(0.5) with boxxyerror fs transparent pattern 4 "
              "noborder lc rgb '#000000', '' index "
           << b << " using 1:2:5 with labels font ',6'\n";
    }
    body << "unset multiplot\n";
    if (render_figure(ctx.figures, stem, data.str(), body.str(), 1200, 300 * rows)) {
      ctx.doc.figure(stem,
                     "Median q / 2.366 over all trials per method, N = " + fmt(n) +
                         ": the number in each cell; colour log10 of it (white: as accurate "
                         "as KCR allows, red: worse, blue: below the bound, possible for a "
                         "biased fit). Grey: half or more of the fits failed (the median is "
                         "undefined; the cell gives the failure rate). Hatched: more than 5 % "
                         "failed. Look for where each method's cells turn red or grey: "
                         "short arcs and high noise.");
    }
  }
  // Error against σ on the dissertation's 60° arc, against the bound's median: the median of
  // ‖e‖ for a Gaussian efficient estimator (kcr.csv), not its rms, so like is set against like.
  std::map<std::string, double> kcr_median;
  if (std::filesystem::exists(ctx.dir / "kcr.csv")) {
    const Table k = Table::read(ctx.dir / "kcr.csv");
    if (k.has("kcr_median_center")) {
      for (std::size_t r = 0; r < k.rows(); ++r) {
        kcr_median[k.at(r, "scenario")] = k.number(r, "kcr_median_center");
      }
    }
  }
  const double n0 = *counts.begin();
  std::ostringstream data;
  std::ostringstream plot;
  plot << "set logscale xy\nset xlabel 'noise σ/R'\nset ylabel 'median centre error ‖ĉ − c‖ / R'\n"
       << "set key outside right top font ',8'\nset grid\nplot ";
  int block = 0;
  for (const auto& m : methods) {
    for (const auto r : s.where("method", m)) {
      if (s.number(r, "n_points") == n0 && s.number(r, "arc_deg") == 60.0) {
        const double v = s.number(r, "median_center_error");
        data << s.number(r, "sigma_over_r") << ' ' << (std::isfinite(v) ? v : NAN) << '\n';
      }
    }
    data << "\n\n";
    plot << (block ? ", " : "") << "'noise_arc_sweep_sigma.dat' index " << block
         << " using 1:2 with linespoints title '" << m << "'";
    ++block;
  }
  for (std::size_t r = 0; r < s.rows(); ++r) {
    if (s.at(r, "method") == methods.front() && s.number(r, "n_points") == n0 &&
        s.number(r, "arc_deg") == 60.0 && kcr_median.count(s.at(r, "scenario"))) {
      data << s.number(r, "sigma_over_r") << ' ' << kcr_median[s.at(r, "scenario")] << '\n';
    }
  }
  if (!kcr_median.empty()) {
    plot << ", 'noise_arc_sweep_sigma.dat' index " << block
         << " using 1:2 with lines dt 2 lw 2 lc rgb 'black' title 'KCR: median ‖e‖ of an "
            "efficient Gaussian estimate'";
  }
  plot << "\n";
  if (render_figure(ctx.figures, "noise_arc_sweep_sigma", data.str(), plot.str())) {
    ctx.doc.figure(
        "noise_arc_sweep_sigma",
        "Median centre error over all trials against σ/R on the 60° arc, N = " + fmt(n0) +
            ", with the bound's median (dashed: the median of ‖e‖ when e is Gaussian "
            "with the KCR covariance, 0.67–0.83 × its rms). Look at the distance of "
            "each line above the dashed one: that is the method's loss of efficiency; "
            "a missing point means half or more of the fits failed.");
  }
  // Findings: breakdowns per method, and per cell which methods are tied with the best by the
  // decision rule (failure rates beside every name).
  std::vector<std::string> findings;
  int clean_methods = 0;
  for (const auto& m : methods) {
    int cells = 0, bad = 0, undefined = 0;
    std::string worst;
    double worst_q = 0;
    for (const auto r : s.where("method", m)) {
      ++cells;
      if (!std::isfinite(s.number(r, "q_median_ratio"))) ++undefined;
      if (broken(s, r)) {
        ++bad;
        if (s.number(r, "q_median_ratio") > worst_q) {
          worst_q = s.number(r, "q_median_ratio");
          worst = s.at(r, "scenario") + ", median q / 2.366 = " + fmt(worst_q) + ", " +
                  fmt(100.0 * s.number(r, "failure_rate"), 3) + " % failed";
        }
      }
    }
    if (bad == 0) ++clean_methods;
    findings.push_back(
        m + ": breaks down in " + std::to_string(bad) + " of " + std::to_string(cells) + " cells" +
        (undefined ? " (" + std::to_string(undefined) + " with half or more of the fits failed)"
                   : "") +
        (bad ? "; worst " + worst : ""));
  }
  const Metric q_metric{"q_median_ratio", "se_q_median_ratio", "median q / 2.366", "", 1.0};
  std::map<std::string, int> best_or_tied;
  int decided = 0;
  const auto scenarios = s.distinct("scenario");
  for (const auto& scenario : scenarios) {
    auto vals = values(s, scenario, q_metric);
    if (vals.size() < 2) continue;
    const auto best =
        *std::min_element(vals.begin(), vals.end(), [](const MethodValue& a, const MethodValue& b) {
          return std::abs(a.value - 1.0) < std::abs(b.value - 1.0);
        });
    int tied = 0;
    for (const auto& v : vals) {
      if (v.method == best.method || !compare(best, v, 1.0).distinguishable) {
        ++best_or_tied[v.method];
        ++tied;
      }
    }
    if (tied == 1) ++decided;
  }
  std::string tally =
      "Closest to the bound (median q / 2.366 nearest 1) or within 2 SE of the "
      "closest, over " +
      std::to_string(scenarios.size()) + " cells: ";
  int k = 0;
  for (const auto& m : methods)
    tally += (k++ ? ", " : "") + m + " " + std::to_string(best_or_tied[m]);
  tally += ". A single method is ahead by more than 2 SE in " + std::to_string(decided) +
           " cells; in the others the trial count does not separate the leaders.";
  findings.push_back(tally);
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
  ctx.summary = {
      "Every 2D circle fit against the KCR bound over noise σ/R, arc span and point count "
      "(medians over all trials, failures as infinite errors).",
      std::to_string(clean_methods) + " of " + std::to_string(methods.size()) +
          " methods stay within twice the efficient error and 5 % failures in every "
          "cell; the maps show where the others break down.",
      "New: the seed studies one setting only (60°, σ = 0.06 R)."};
}

}  // namespace arcid::reports
