// Internal: findings that compare methods on every metric of a summary table, with a decision
// rule instead of a bare ranking.
//
// Decision rule: two methods differ on a metric when their values differ by at least two
// standard errors of the difference, se_d = √(se_a² + se_b²) (independent runs; the methods of
// one study see the same noisy data, so this is conservative: shared noise only shrinks se_d).
// Below that the finding says "indistinguishable at this trial count", and, when a difference
// was measured, how many trials per cell would make it two standard errors: se shrinks as
// 1/√n, so n·(2·se_d/|d|)². Every method a finding names carries its failure rate, so a rank
// can always be read against how often the method gave up.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "table.hpp"

namespace arcid::reports {

// One column of summary.csv a finding compares: an error (better when smaller), or a ratio to
// the KCR bound (better when closer to `target` = 1).
struct Metric {
  std::string column;      // e.g. "median_center_error" (all trials, failures as infinite)
  std::string se_column;   // its standard error, "" when it has none
  std::string label;       // e.g. "median centre distance"
  std::string unit;        // e.g. "mm", "°", "" (appended to values)
  double target = 0.0;     // the ideal value: 0 for errors, 1 for ratios to the bound
  bool is_signed = false;  // a signed error (a bias): compared by |value|, no ratios
};

// A method's value on one metric in one scenario.
struct MethodValue {
  std::string method;
  double value = 0.0;
  double se = 0.0;  // NaN when the column has no standard error
  double failure_rate = 0.0;
  int trials = 0;
};

// The outcome of comparing two methods on one metric.
struct Comparison {
  MethodValue better, worse;  // better: closer to the target (or `a` when tied)
  double target = 0.0;
  double difference = 0.0;  // |distance(worse) − distance(better)| from the target
  double se_difference = 0.0;
  bool distinguishable = false;  // difference ≥ 2 se_difference
  // Trials per method at which this difference would be two standard errors (0 when no
  // difference was measured or it is already distinguishable).
  long long trials_to_settle = 0;
};

// Compares two methods' distances from `target` (0 for errors, 1 for ratios to the bound).
Comparison compare(const MethodValue& a, const MethodValue& b, double target = 0.0);

// "name (value ± se unit; f % failed)"; a value of +inf reads "undefined: half or more failed".
std::string describe(const MethodValue& m, const std::string& unit);
// "A … vs B …: 2.8× (difference d ± se, k SE)" or "… indistinguishable at n trials (…)"; the
// ratio only when `ratio` (not for signed errors).
std::string describe(const Comparison& c, const std::string& unit, bool ratio = true);

// The values of `metric` for every method of `scenario` in a summary table (rows in file order).
std::vector<MethodValue> values(const Table& summary, const std::string& scenario,
                                const Metric& metric);

// One line per metric (for a scenario): the best method, whether it is distinguishable from the
// runner-up, and the largest ratio between methods; then the metrics sorted by how far apart
// their best and worst methods are. Metrics the table lacks are skipped.
std::vector<std::string> every_metric_findings(const Table& summary, const std::string& scenario,
                                               const std::vector<Metric>& metrics);

// A statement of the seed checked against the data: method `a` is better than method `b` on
// `metric` (or, with `at_least_as_good`, not worse: better or indistinguishable).
struct SeedClaim {
  std::string claim;  // the seed's words, paraphrased
  std::string a, b;
  Metric metric;
  bool at_least_as_good = false;
};
// "Seed: <claim> — holds / does not hold / not settled at n trials: <comparison>"; nullopt when
// the table lacks a method or the metric.
std::optional<std::string> check_claim(const Table& summary, const std::string& scenario,
                                       const SeedClaim& claim);

}  // namespace arcid::reports
