// Report section of fitter-comparison: the dissertation's 2D comparison (sec. 4.3).
#include <algorithm>
#include <cmath>
#include <map>

#include "findings.hpp"
#include "sections.hpp"

namespace arcid::reports {
namespace {

struct Ranked {
  std::string method;
  double value;
};

std::size_t rank_of(const std::vector<Ranked>& r, const std::string& method) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i].method == method) return i + 1;
  }
  return 0;
}

// The metrics a circle fit is compared on: medians over all trials (failures as infinite
// errors), the failure rate itself, and the mean-based ratios over the converged trials (over
// all trials a mean is infinite after one failure, so the failure rate stands beside them).
std::vector<Metric> circle2_metrics() {
  return {
      {"failure_rate", "se_failure_rate", "failure rate", "", 0.0},
      {"median_center_error", "se_median_center_error", "median centre distance", "R", 0.0},
      {"median_radius_error", "se_median_radius_error", "median |R̂ − R|", "R", 0.0},
      {"q_median_ratio", "se_q_median_ratio", "median q / 2.366", "", 1.0},
      {"bias_radius_converged", "se_bias_radius_converged", "radius bias (converged trials)", "R",
       0.0, true},
      {"q_mean_ratio_converged", "se_q_mean_ratio_converged", "mean q / 3 (converged trials)", "",
       1.0},
      {"mse_kcr_a_converged", "se_mse_kcr_a_converged", "MSE/KCR of a (converged trials)", "", 1.0},
      {"mse_kcr_b_converged", "se_mse_kcr_b_converged", "MSE/KCR of b (converged trials)", "", 1.0},
      {"mse_kcr_R_converged", "se_mse_kcr_R_converged", "MSE/KCR of R (converged trials)", "",
       1.0}};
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
      "failure rate and the radius bias. Medians and quantiles are over ALL trials, a failed trial "
      "(status not ok, a non-finite estimate or R̂ > 10 R) counting as an infinite error, so a "
      "method cannot look more accurate by giving up on the hardest trials; columns marked "
      "'converged' are over the trials that did not fail. The seed reports no numbers, only its "
      "conclusion that the Riemann-sphere fit was the most accurate and fast.");
  std::vector<std::string> findings;
  const auto scenarios = summary.distinct("scenario");
  for (const auto& scenario : scenarios) {
    const auto rows = summary.where("scenario", scenario);
    std::vector<std::vector<std::string>> table;
    for (const auto r : rows) {
      const auto it = ns.find({scenario, summary.at(r, "method")});
      table.push_back(
          {summary.at(r, "method"),
           fmt_se(summary.number(r, "failure_rate"), summary.number(r, "se_failure_rate")),
           fmt_se(summary.number(r, "median_center_error"),
                  summary.number(r, "se_median_center_error")),
           fmt(summary.number(r, "median_center_error_converged")),
           fmt_se(summary.number(r, "median_radius_error"),
                  summary.number(r, "se_median_radius_error")),
           fmt_se(summary.number(r, "bias_radius_converged"),
                  summary.number(r, "se_bias_radius_converged")),
           fmt_se(summary.number(r, "q_median_ratio"), summary.number(r, "se_q_median_ratio")),
           fmt(summary.number(r, "q_mean_ratio_converged")),
           fmt(summary.number(r, "mse_kcr_a_converged")) + " · " +
               fmt(summary.number(r, "mse_kcr_b_converged")) + " · " +
               fmt(summary.number(r, "mse_kcr_R_converged")),
           fmt(summary.number(r, "mean_iterations")),
           it == ns.end() ? "—" : fmt(it->second / 1000.0)});
    }
    const std::string n = summary.at(rows.front(), "n_points");
    ctx.doc.table(
        {"method", "failure rate", "median centre distance", "(converged only)", "median abs ΔR",
         "mean ΔR (bias, converged)", "median q / 2.366", "mean q / 3 (converged)",
         "MSE/KCR of a · b · R (converged)", "mean iterations", "median time (µs)"},
        table,
        "N = " + n + " (" + summary.at(rows.front(), "trials") +
            " trials; ± one standard error; medians over all trials, failures as "
            "infinite errors).");
    for (auto& line : every_metric_findings(summary, scenario, circle2_metrics())) {
      findings.push_back("N = " + n + ", " + line);
    }
    if (!ns.empty()) {
      const auto failed = [&](const std::string& method) {
        for (const auto r : rows) {
          if (summary.at(r, "method") == method) {
            return fmt(100.0 * summary.number(r, "failure_rate"), 3) + " % failed";
          }
        }
        return std::string("failure rate unknown");
      };
      std::vector<Ranked> by_time;
      for (const auto r : rows) {
        const auto it = ns.find({scenario, summary.at(r, "method")});
        if (it != ns.end()) by_time.push_back({it->first.second, it->second});
      }
      std::sort(by_time.begin(), by_time.end(),
                [](const Ranked& a, const Ranked& b) { return a.value < b.value; });
      std::string timing = "N = " + n +
                           ", time per fit (one timing per method, no standard "
                           "error: read small differences as noise): fastest " +
                           by_time.front().method + " (" + fmt(by_time.front().value / 1000.0) +
                           " µs; " + failed(by_time.front().method) + ")";
      if (rank_of(by_time, "riemann") > 0) {
        timing += "; Riemann ranks " + std::to_string(rank_of(by_time, "riemann")) + " of " +
                  std::to_string(by_time.size()) + " (" + fmt(ns[{scenario, "riemann"}] / 1000.0) +
                  " µs; " + failed("riemann") + ")";
      }
      findings.push_back(timing + ".");
    }
  }
  // The seed's conclusion, checked at the largest N against the best other method by the
  // seed's two accuracy criteria.
  std::vector<std::string> seed;
  const std::string last = scenarios.back();
  for (const Metric& m : {circle2_metrics()[1], circle2_metrics()[2]}) {
    auto vals = values(summary, last, m);
    vals.erase(std::remove_if(vals.begin(), vals.end(),
                              [](const MethodValue& v) { return v.method == "riemann"; }),
               vals.end());
    if (vals.empty()) continue;
    const auto best = std::min_element(
        vals.begin(), vals.end(),
        [](const MethodValue& a, const MethodValue& b) { return a.value < b.value; });
    if (auto text = check_claim(
            summary, last,
            {"the Riemann fit is the most accurate (against the best other "
             "method, " +
                 best->method +
                 ", N = " + summary.at(summary.where("scenario", last).front(), "n_points") + ")",
             "riemann", best->method, m, false})) {
      seed.push_back(*text);
    }
  }
  const Table trials = Table::read(ctx.dir / "trials.csv");
  const std::string first = scenarios.front();
  if (boxplot_by_method(ctx, trials, first, "center_error", "fitter_comparison_center",
                        "centre distance ‖ĉ − c‖ (units of R)", true)) {
    ctx.doc.figure("fitter_comparison_center",
                   "Centre distance per method, " + first +
                       ", over all trials (log scale; failures drawn at the dotted line). Look "
                       "at the black medians against the table, and at how much the boxes "
                       "overlap: where they do, single trials often rank the methods the other "
                       "way.");
  }
  if (boxplot_by_method(ctx, trials, first, "radius_error", "fitter_comparison_radius",
                        "|R̂ − R| (units of R)", true)) {
    ctx.doc.figure("fitter_comparison_radius",
                   "Absolute radius error |R̂ − R| per method, " + first +
                       ", over all trials (log scale; both signs of R̂ − R included). Look at "
                       "the boxes that sit high: the bias column of the table says whether their "
                       "radii are too small or too large.");
  }
  ctx.doc.heading(3, "Finding");
  ctx.doc.bullets(findings);
  ctx.doc.heading(3, "The seed's statements");
  ctx.doc.bullets(seed);
  ctx.doc.paragraph(
      "Exact-arithmetic identities explain equal rows: Kasa ≡ Thomas–Chan, and LM, trust region "
      "and Landau converge to the same geometric minimum (differing only in iterations, time and "
      "how often the iteration cap stops them).");
  // Opening summary: the largest N decides (it has the smallest standard errors per trial).
  const auto centre = values(summary, last, circle2_metrics()[1]);
  std::string best_line;
  if (!centre.empty()) {
    const auto best = std::min_element(
        centre.begin(), centre.end(),
        [](const MethodValue& a, const MethodValue& b) { return a.value < b.value; });
    int tied = 0;
    for (const auto& v : centre) {
      if (v.method != best->method && !compare(*best, v).distinguishable) ++tied;
    }
    best_line = "At N = " + summary.at(summary.where("scenario", last).front(), "n_points") +
                " the smallest median centre distance over all trials is " + describe(*best, "R") +
                (tied ? ", with " + std::to_string(tied) + " other methods within 2 standard errors"
                      : ", ahead of every other method") +
                ".";
  }
  ctx.summary = {
      "Every 2D circle fit on a noisy 60° arc (σ = 0.06 R), compared on centre, "
      "radius, failures and time.",
      best_line,
      seed.empty() ? std::string("The seed's claim could not be checked.") : seed.front()};
}

}  // namespace arcid::reports
