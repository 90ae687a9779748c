// The finding generator on planted summary tables: it must find a planted difference, must not
// rank a planted tie, and must not let a method that fails on the hard trials look better.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "arcid/experiments/records.hpp"
#include "arcid/experiments/runner.hpp"
#include "findings.hpp"

namespace arcid::reports {
namespace {

namespace fs = std::filesystem;

// A summary.csv with the columns the finding generator reads.
struct Row {
  std::string method;
  double median, se, failure_rate;
};

Table planted(const std::string& name, const std::vector<Row>& rows, int trials = 1000) {
  const fs::path path =
      fs::temp_directory_path() / ("arcid_findings_" + std::to_string(::getpid()) + name + ".csv");
  {
    std::ofstream out(path);
    out << "scenario,method,trials,failure_rate,se_failure_rate,median_center_error,"
           "se_median_center_error\n";
    for (const Row& r : rows) {
      out << "s," << r.method << ',' << trials << ',' << r.failure_rate << ",0.001," << r.median
          << ',' << r.se << '\n';
    }
  }
  Table t = Table::read(path);
  fs::remove(path);
  return t;
}

const Metric kCentre{"median_center_error", "se_median_center_error", "median centre distance",
                     "mm", 0.0};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Compare, TwoStandardErrorRule) {
  // se_d = √(0.03² + 0.04²) = 0.05: a difference of 0.1005 is 2.01 SE, of 0.0995 is 1.99 SE.
  const MethodValue a{"a", 1.0, 0.03, 0.0, 1000};
  const MethodValue far{"far", 1.1005, 0.04, 0.0, 1000};
  const MethodValue near{"near", 1.0995, 0.04, 0.0, 1000};
  const Comparison c1 = compare(a, far);
  EXPECT_TRUE(c1.distinguishable);
  EXPECT_EQ(c1.better.method, "a");
  EXPECT_NEAR(c1.se_difference, 0.05, 1e-15);
  EXPECT_EQ(c1.trials_to_settle, 0);
  const Comparison c2 = compare(near, a);  // argument order does not matter
  EXPECT_FALSE(c2.distinguishable);
  EXPECT_EQ(c2.better.method, "a");
  // 2 SE at n·(2·0.05/0.0995)² = 1000·1.0101 → 1011 trials.
  EXPECT_EQ(c2.trials_to_settle, 1011);
}

TEST(Compare, TargetOneForRatiosToTheBound) {
  // A ratio of 0.95 is closer to the efficient 1 than 1.2, though larger than 0.6.
  const MethodValue a{"a", 0.95, 0.01, 0.0, 1000}, b{"b", 1.2, 0.01, 0.0, 1000},
      c{"c", 0.6, 0.01, 0.0, 1000};
  EXPECT_EQ(compare(a, b, 1.0).better.method, "a");
  EXPECT_EQ(compare(b, c, 1.0).better.method, "b");
}

TEST(Compare, UndefinedMedianIsJudgedByTheFailureRates) {
  // Half or more failed: the all-trial median is +inf. Against a method that fails rarely the
  // failure rates decide, by the same rule.
  const MethodValue ok{"ok", 0.2, 0.01, 0.01, 1000}, quit{"quit", INFINITY, INFINITY, 0.6, 1000};
  const Comparison c = compare(quit, ok);
  EXPECT_EQ(c.better.method, "ok");
  EXPECT_TRUE(c.distinguishable);
  EXPECT_TRUE(contains(describe(c, ""), "undefined"));
}

TEST(Findings, FindsAPlantedDifference) {
  // The seed-like case: one method has 2.8× the error of another, far beyond 2 SE.
  const Table t = planted("diff", {{"hyper", 2.24, 0.05, 0.0},
                                   {"lm+constrained", 6.29, 0.1, 0.0},
                                   {"geometric", 2.25, 0.05, 0.0}});
  const auto lines = every_metric_findings(t, "s", {kCentre});
  ASSERT_EQ(lines.size(), 2u);  // the "where they differ most" line and one per metric
  EXPECT_TRUE(contains(lines[0], "median centre distance 2.81×")) << lines[0];
  EXPECT_TRUE(contains(lines[1], "lowest: hyper (2.24 ± 0.05 mm; 0 % failed)")) << lines[1];
  // hyper and geometric are tied (0.01 apart, se_d 0.07): named as indistinguishable, not ranked.
  EXPECT_TRUE(contains(lines[1], "indistinguishable from it at 1000 trials: geometric"))
      << lines[1];
  EXPECT_TRUE(contains(lines[1], "Largest difference: hyper")) << lines[1];
  EXPECT_TRUE(contains(lines[1], "lm+constrained (6.29 ± 0.1 mm; 0 % failed): 2.81×")) << lines[1];
  const auto claim = check_claim(
      t, "s", {"the nonlinear method is as accurate", "lm+constrained", "hyper", kCentre, true});
  ASSERT_TRUE(claim.has_value());
  EXPECT_TRUE(contains(*claim, "does not hold")) << *claim;
  const auto reverse = check_claim(
      t, "s",
      {"the linear method is at least as accurate", "hyper", "lm+constrained", kCentre, true});
  ASSERT_TRUE(reverse.has_value());
  EXPECT_TRUE(contains(*reverse, "— holds (")) << *reverse;
}

TEST(Findings, DoesNotRankAPlantedTie) {
  // Three methods within one standard error of each other.
  const Table t = planted(
      "tie", {{"a", 0.220, 0.004, 0.0}, {"b", 0.218, 0.004, 0.0}, {"c", 0.221, 0.004, 0.0}});
  const auto lines = every_metric_findings(t, "s", {kCentre});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(contains(lines[0], "nowhere")) << lines[0];
  EXPECT_TRUE(contains(lines[1], "every method is indistinguishable from it at 1000 trials"))
      << lines[1];
  EXPECT_FALSE(contains(lines[1], "ahead")) << lines[1];
  EXPECT_TRUE(contains(lines[1], "trials would settle it")) << lines[1];
  const auto claim = check_claim(t, "s", {"b is the most accurate", "b", "a", kCentre, false});
  ASSERT_TRUE(claim.has_value());
  EXPECT_TRUE(contains(*claim, "not settled at 1000 trials")) << *claim;
  EXPECT_FALSE(check_claim(t, "s", {"x", "b", "missing", kCentre, false}).has_value());
}

TEST(Findings, AMethodThatGivesUpOnHardTrialsDoesNotLookBetter) {
  // End to end through the experiments' aggregation: "steady" has errors 1..1000 (units of
  // 0.001); "quitter" the same errors but fails on the 30 % largest. Over converged trials the
  // quitter's median is 0.35, far below steady's 0.5; over all trials (failures infinite) it is
  // 0.5 as well, so the finding must not put the quitter ahead.
  std::vector<exp::TrialRecord> records;
  const int n = 1000;
  for (int t = 0; t < n; ++t) {
    for (int m = 0; m < 2; ++m) {
      exp::TrialRecord r;
      r.scenario = 0;
      r.method = m;
      r.trial = t;
      r.status = FitStatus::ok;
      r.failed = m == 1 && t >= 700;
      r.center_error = 0.001 * (t + 1);
      r.radius_error = 0.0;
      records.push_back(r);
    }
  }
  exp::Study study;
  study.experiment = "planted";
  study.scenarios = {{"s", 20, 0.1, {}}};
  study.methods = {"steady", "quitter"};
  const std::string csv = exp::summary_csv(study, exp::summarize(records, 1, 2, 0));
  const fs::path path =
      fs::temp_directory_path() / ("arcid_quitter_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << csv;
  const Table t = Table::read(path);
  fs::remove(path);
  ASSERT_TRUE(t.has("median_center_error_converged"));
  EXPECT_NEAR(t.number(1, "median_center_error_converged"), 0.3505, 1e-12);
  EXPECT_NEAR(t.number(1, "median_center_error"), 0.5005, 1e-12);  // = steady's
  EXPECT_NEAR(t.number(0, "median_center_error"), 0.5005, 1e-12);
  const auto lines = every_metric_findings(
      t, "s", {{"failure_rate", "se_failure_rate", "failure rate", "", 0.0}, kCentre});
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(contains(lines[1], "lowest: steady (0 ± ")) << lines[1];  // failure rate
  EXPECT_TRUE(contains(lines[1], "ahead of every other method")) << lines[1];
  EXPECT_TRUE(contains(lines[2], "every method is indistinguishable")) << lines[2];
  EXPECT_TRUE(contains(lines[2], "30 % failed")) << lines[2];
}

}  // namespace
}  // namespace arcid::reports
