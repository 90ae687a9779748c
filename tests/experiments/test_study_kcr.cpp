// End to end through a circle study (noise-arc-sweep at its quick size, Hyper and Kåsa): the
// per-parameter MSE/KCR columns of summary.csv are ≈ 1 for both on a full circle at small σ
// (every algebraic fit attains KCR to leading order there), Kåsa's is a known multiple of
// Hyper's on a short noisy arc (its essential bias), and trials.csv's failure flags follow the
// stated rule (status not ok, non-finite, or R̂ > 10 R).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "csv_rows.hpp"

namespace arcid::exp {
namespace {

namespace fs = std::filesystem;
using test::csv_number;
using test::CsvRow;

// Under ASan every fit is ~10× slower: fewer trials, wider bands (they scale as 1/√trials).
#if defined(__SANITIZE_ADDRESS__)
constexpr int kTrials = 400;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kTrials = 400;
#else
constexpr int kTrials = 2000;
#endif
#else
constexpr int kTrials = 2000;
#endif

struct SweepRun {
  std::vector<CsvRow> summary, trials;
};

const SweepRun& sweep() {
  static const SweepRun run = [] {
    static const std::vector<Circle2Method> methods{*find_circle2_method("hyper"),
                                                    *find_circle2_method("kasa")};
    const fs::path dir =
        fs::temp_directory_path() / ("arcid_study_kcr_" + std::to_string(::getpid()));
    RunConfig cfg;
    cfg.quick = true;
    cfg.trials = kTrials;
    cfg.seed = 19;
    cfg.progress = false;
    cfg.out = dir;
    find_experiment("noise-arc-sweep")->run(cfg, MethodSet{methods}, dir);
    SweepRun r{test::parse_csv_rows(test::read_text_file(dir / "summary.csv")),
               test::parse_csv_rows(test::read_text_file(dir / "trials.csv"))};
    fs::remove_all(dir);
    return r;
  }();
  return run;
}

const CsvRow& cell(const std::string& scenario, const std::string& method) {
  for (const CsvRow& r : sweep().summary) {
    if (r.at("scenario") == scenario && r.at("method") == method) return r;
  }
  ADD_FAILURE() << "no row " << scenario << " " << method;
  return sweep().summary.front();
}

TEST(StudyKcr, EveryParameterAttainsTheBoundOnAFullCircleAtSmallNoise) {
  // e_k²/KCR_kk ~ χ²₁ to leading order: mean 1, SD √2, so its mean over N trials has SE
  // √(2/N) (0.032 at N = 2000); the reported SE must agree with that, and the mean lie within 5 of
  // them plus the O(σ/R) = 1e-3 second-order terms.
  for (const std::string method : {"hyper", "kasa"}) {
    const CsvRow& r = cell("n20_arc360_sigma0.001", method);
    EXPECT_EQ(csv_number(r, "failures"), 0) << method;
    for (const std::string p : {"a", "b", "R"}) {
      const double ratio = csv_number(r, "mse_kcr_" + p), se = csv_number(r, "se_mse_kcr_" + p);
      // The reported SE is itself estimated: the sample SD of a χ²₁ quantity (kurtosis 15) has a
      // relative SE of √14/(2√N), 9 % at N = 400 (the ASan count); 5 of those, at least 30 %.
      const double relative = std::max(0.3, 5.0 * std::sqrt(14.0) / (2.0 * std::sqrt(kTrials)));
      EXPECT_NEAR(se, std::sqrt(2.0 / kTrials), relative * std::sqrt(2.0 / kTrials)) << method << p;
      EXPECT_NEAR(ratio, 1.0, 5.0 * std::sqrt(2.0 / kTrials) + 0.01) << method << " " << p;
    }
    // q sums the three: its mean ratio is the mean of theirs within the same noise.
    EXPECT_NEAR(csv_number(r, "q_mean_ratio"), 1.0, 5.0 * std::sqrt(2.0 / kTrials) + 0.01);
  }
}

TEST(StudyKcr, KasasRadiusOnAShortNoisyArcIsAKnownMultiple) {
  // 60° arc, 20 points, σ/R = 0.03: Kåsa's radius MSE is 3.26 KCR (its essential bias towards
  // small circles adds to the variance), Hyper's 1.34 (no essential bias; second-order terms
  // only), measured with this seed over 2000 trials; within 5 of the reported SEs, which also
  // covers the fewer trials under ASan. Kåsa's is more than twice Hyper's (the seed's setting,
  // 100 points at σ/R = 0.006, has Kåsa at 2.6 and the others at 0.96).
  const CsvRow& hyper = cell("n20_arc60_sigma0.03", "hyper");
  const CsvRow& kasa = cell("n20_arc60_sigma0.03", "kasa");
  EXPECT_NEAR(csv_number(hyper, "mse_kcr_R"), 1.343, 5.0 * csv_number(hyper, "se_mse_kcr_R"));
  EXPECT_NEAR(csv_number(kasa, "mse_kcr_R"), 3.256, 5.0 * csv_number(kasa, "se_mse_kcr_R"));
  EXPECT_GT(csv_number(kasa, "mse_kcr_R"), 2.0 * csv_number(hyper, "mse_kcr_R"));
}

TEST(StudyKcr, FailureFlagsFollowTheStatedRule) {
  // R = 1 in every cell: failed ⇔ status not ok, a non-finite estimate, or R̂ = 1 + error > 10.
  int checked = 0, large = 0;
  for (const CsvRow& t : sweep().trials) {
    const double radius = 1.0 + csv_number(t, "radius_error");
    const bool expected = t.at("status") != "ok" || !std::isfinite(radius) || radius > 10.0;
    EXPECT_EQ(t.at("failed") == "1", expected)
        << t.at("scenario") << " " << t.at("method") << " trial " << t.at("trial");
    ++checked;
    large += radius > 10.0 ? 1 : 0;
  }
  EXPECT_EQ(checked, 30 * 2 * kTrials);
  EXPECT_GT(large, 0);  // the rule is exercised: some hard-cell fits are more than 10× too large
}

}  // namespace
}  // namespace arcid::exp
