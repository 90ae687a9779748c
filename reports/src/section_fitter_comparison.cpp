// Report section of fitter-comparison: the dissertation's 2D comparison (sec. 4.3).
#include <algorithm>
#include <cmath>
#include <map>

#include "sections.hpp"

namespace arcid::reports {
namespace {

struct Ranked {
  std::string method;
  double value;
};

std::vector<Ranked> ranking(const Table& t, const std::vector<std::size_t>& rows,
                            const std::string& column) {
  std::vector<Ranked> out;
  for (const auto r : rows) out.push_back({t.at(r, "method"), t.number(r, column)});
  std::stable_sort(out.begin(), out.end(), [](const Ranked& a, const Ranked& b) {
    return (std::isnan(b.value) && !std::isnan(a.value)) || a.value < b.value;
  });
  return out;
}

std::size_t rank_of(const std::vector<Ranked>& r, const std::string& method) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i].method == method) return i + 1;
  }
  return 0;
}

}  // namespace

void render_fitter_comparison(const SectionContext& ctx) {
  const Table summary = Table::read(ctx.dir / "summary.csv");
  const bool have_timing = std::filesystem::exists(ctx.dir / "timing.csv");
  std::map<std::pair<std::string, std::string>, double> ns;
  if (have_timing) {
    const Table timing = Table::read(ctx.dir / "timing.csv");
    for (std::size_t r = 0; r < timing.rows(); ++r) {
      ns[{timing.at(r, "scenario"), timing.at(r, "method")}] =
          timing.number(r, "median_ns_per_fit");
    }
  }
  ctx.doc.paragraph(
      "Setting: a 60° arc of a circle with R = 1, N points evenly spaced including both ends, "
      "Gaussian noise σ = 0.06 on each coordinate (the seed gives no radius or point count; "
      "R = 1 and N ∈ {20, 50, 100} are our choice). Criteria as in the seed: the distance between "
      "estimated and true centre, the radius difference, and execution time; added here: the "
      "KCR-normalised error q (mean/3 and median/2.366 are 1 for an efficient estimator) and per "
      "parameter the mean squared error over its KCR variance (1 for an efficient estimator), the "
      "failure rate and the radius bias. The seed reports no numbers, only its conclusion that "
      "the Riemann-sphere fit was the most accurate and fast.");
  std::vector<std::string> findings;
  for (const auto& scenario : summary.distinct("scenario")) {
    const auto rows = summary.where("scenario", scenario);
    std::vector<std::vector<std::string>> table;
    for (const auto r : rows) {
      const auto it = ns.find({scenario, summary.at(r, "method")});
      table.push_back(
          {summary.at(r, "method"),
           fmt_se(summary.number(r, "median_center_error"),
                  summary.number(r, "se_median_center_error")),
           fmt_se(summary.number(r, "median_radius_error"),
                  summary.number(r, "se_median_radius_error")),
           fmt_se(summary.number(r, "bias_radius"), summary.number(r, "se_bias_radius")),
           fmt_se(summary.number(r, "q_median_ratio"), summary.number(r, "se_q_median_ratio")),
           fmt(summary.number(r, "q_mean_ratio")),
           fmt(summary.number(r, "mse_kcr_a")) + " · " + fmt(summary.number(r, "mse_kcr_b")) +
               " · " + fmt(summary.number(r, "mse_kcr_R")),
           fmt(summary.number(r, "failure_rate")), fmt(summary.number(r, "mean_iterations")),
           it == ns.end() ? "—" : fmt(it->second / 1000.0)});
    }
    const std::string n = summary.at(rows.front(), "n_points");
    ctx.doc.table(
        {"method", "median centre distance", "median abs ΔR", "mean ΔR (bias)", "median q / 2.366",
         "mean q / 3", "MSE/KCR of a · b · R", "failure rate", "mean iterations",
         "median time (µs)"},
        table,
        "N = " + n + " (" + summary.at(rows.front(), "trials") + " trials; ± one standard error).");
    const auto by_centre = ranking(summary, rows, "median_center_error");
    const auto by_q = ranking(summary, rows, "q_median_ratio");
    std::string finding = "N = " + n + ": smallest median centre distance " +
                          by_centre.front().method + " (" + fmt(by_centre.front().value) + ")";
    if (rank_of(by_centre, "riemann") > 0) {
      finding += "; Riemann ranks " + std::to_string(rank_of(by_centre, "riemann")) + " of " +
                 std::to_string(by_centre.size()) + " by centre distance and " +
                 std::to_string(rank_of(by_q, "riemann")) + " by median q";
    }
    finding += ".";
    if (!ns.empty()) {
      std::vector<Ranked> by_time;
      for (const auto r : rows) {
        const auto it = ns.find({scenario, summary.at(r, "method")});
        if (it != ns.end()) by_time.push_back({it->first.second, it->second});
      }
      std::sort(by_time.begin(), by_time.end(),
                [](const Ranked& a, const Ranked& b) { return a.value < b.value; });
      finding += " Fastest: " + by_time.front().method + " (" +
                 fmt(by_time.front().value / 1000.0) + " µs)";
      if (rank_of(by_time, "riemann") > 0) {
        finding += "; Riemann ranks " + std::to_string(rank_of(by_time, "riemann")) + " by time";
      }
      finding += ".";
    }
    findings.push_back(finding);
  }
  const Table trials = Table::read(ctx.dir / "trials.csv");
  const std::string first = summary.distinct("scenario").front();
  if (boxplot_by_method(ctx, trials, first, "center_error", "fitter_comparison_center",
                        "centre distance (units of R)", true)) {
    ctx.doc.figure("fitter_comparison_center",
                   "Centre distance per method, " + first +
                       " (boxes: quartiles; whiskers: 5th–95th percentile; log scale).");
  }
  if (boxplot_by_method(ctx, trials, first, "radius_error", "fitter_comparison_radius",
                        "|R̂ − R| (units of R)", true)) {
    ctx.doc.figure("fitter_comparison_radius", "Radius difference per method, " + first + ".");
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
  ctx.doc.paragraph(
      "Whether the seed's conclusion holds depends on the statistic: on a 60° arc with σ/R = 0.06 "
      "the errors are heavy-tailed (docs/methods.md §3), so rankings by mean and by median differ. "
      "Exact-arithmetic identities explain equal rows: Kasa ≡ Thomas–Chan, and LM, trust region "
      "and Landau converge to the same geometric minimum (differing only in iterations and time).");
}

}  // namespace arcid::reports
