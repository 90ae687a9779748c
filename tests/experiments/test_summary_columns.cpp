// Every non-median column of summary.csv from hand-made trial records with known answers: the q
// ratio divided by its degrees of freedom, each mse_kcr_<p> from its own parameter, RMSE, bias
// and their standard errors over the converged trials (suffix _converged): a failed trial's
// values never enter them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcid/experiments/runner.hpp"
#include "csv_rows.hpp"

namespace arcid::exp {
namespace {

using test::csv_number;
using test::parse_csv_rows;

// Three kept trials and one failed trial whose huge values would show in any column they entered.
std::vector<TrialRecord> hand_made_records(int n_kcr) {
  const double q[] = {2.0, 4.0, 9.0};  // mean 5, sample SD √13
  const double center[] = {3.0, 4.0, 12.0};
  const double radius[] = {1.0, -2.0, 4.0};  // mean 1, sample SD 3
  std::vector<TrialRecord> records;
  for (int t = 0; t < 4; ++t) {
    TrialRecord r;
    r.trial = t;
    r.iterations = t == 3 ? 10 : t + 1;
    r.status = FitStatus::ok;
    r.failed = t == 3;
    r.center_error = t == 3 ? 1e3 : center[t];
    r.radius_error = t == 3 ? 1e3 : radius[t];
    r.q = t == 3 ? 1e3 : q[t];
    // Parameter k's ratios are (k+1)·{1, 2, 3}: mean 2(k+1), SD (k+1).
    for (int k = 0; k < n_kcr; ++k) r.kcr_ratio[k] = t == 3 ? 1e3 : (k + 1) * (t + 1.0);
    records.push_back(r);
  }
  return records;
}

Study one_cell_study(std::vector<std::string> kcr_parameters) {
  Study s;
  s.experiment = "hand";
  s.scenarios = {{"cell", 10, 0.1, {}}};
  s.methods = {"m"};
  s.kcr_parameters = std::move(kcr_parameters);
  return s;
}

TEST(SummaryColumns, EveryNonMedianColumnOfHandMadeRecords) {
  for (const std::vector<std::string>& params :
       {std::vector<std::string>{"a", "b", "R"},
        std::vector<std::string>{"p0", "p1", "p2", "p3", "p4", "p5"}}) {
    const Study study = one_cell_study(params);
    const int dof = static_cast<int>(params.size());
    const auto rows =
        parse_csv_rows(summary_csv(study, summarize(hand_made_records(dof), 1, 1, 0)));
    ASSERT_EQ(rows.size(), 1u);
    const auto& row = rows[0];
    EXPECT_EQ(csv_number(row, "trials"), 4);
    EXPECT_EQ(csv_number(row, "failures"), 1);
    EXPECT_DOUBLE_EQ(csv_number(row, "failure_rate"), 0.25);
    EXPECT_DOUBLE_EQ(csv_number(row, "mean_iterations"), (1 + 2 + 3 + 10) / 4.0);  // every trial
    EXPECT_DOUBLE_EQ(csv_number(row, "rmse_center_converged"),
                     std::sqrt((9.0 + 16.0 + 144.0) / 3.0));
    EXPECT_DOUBLE_EQ(csv_number(row, "bias_radius_converged"), 1.0);
    EXPECT_DOUBLE_EQ(csv_number(row, "se_bias_radius_converged"), 3.0 / std::sqrt(3.0));
    // Over all trials the failure counts as an infinite error (the plain columns).
    EXPECT_EQ(csv_number(row, "rmse_center"), std::numeric_limits<double>::infinity());
    // q has one degree of freedom per KCR parameter: its mean is divided by dof.
    EXPECT_EQ(csv_number(row, "q_dof"), dof);
    EXPECT_DOUBLE_EQ(csv_number(row, "q_mean_ratio_converged"), 5.0 / dof);
    EXPECT_DOUBLE_EQ(csv_number(row, "se_q_mean_ratio_converged"),
                     std::sqrt(13.0) / std::sqrt(3.0) / dof);
    for (int k = 0; k < dof; ++k) {
      const std::string p = params[static_cast<std::size_t>(k)];
      EXPECT_DOUBLE_EQ(csv_number(row, "mse_kcr_" + p + "_converged"), 2.0 * (k + 1)) << p;
      EXPECT_DOUBLE_EQ(csv_number(row, "se_mse_kcr_" + p + "_converged"), (k + 1) / std::sqrt(3.0))
          << p;
    }
  }
}

TEST(SummaryColumns, CellsKeepTheirOwnScenarioAndMethod) {
  Study study = one_cell_study({"a", "b", "R"});
  study.scenarios.push_back({"other", 20, 0.2, {}});
  study.methods.push_back("n");
  std::vector<TrialRecord> records;
  for (int s = 0; s < 2; ++s) {
    for (int m = 0; m < 2; ++m) {
      TrialRecord r;
      r.scenario = s;
      r.method = m;
      r.failed = false;
      r.radius_error = 10.0 * s + m;  // the cell's identity, as its bias
      records.push_back(r);
    }
  }
  const auto rows = parse_csv_rows(summary_csv(study, summarize(records, 2, 2, 0)));
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const int s = static_cast<int>(k / 2), m = static_cast<int>(k % 2);
    EXPECT_EQ(rows[k].at("scenario"), s == 0 ? "cell" : "other");
    EXPECT_EQ(rows[k].at("method"), m == 0 ? "m" : "n");
    EXPECT_EQ(csv_number(rows[k], "n_points"), s == 0 ? 10 : 20);
    EXPECT_DOUBLE_EQ(csv_number(rows[k], "bias_radius"), 10.0 * s + m);
  }
}

TEST(SummaryColumns, AParameterNamedLikeAFixedColumnIsRefused) {
  Study study = one_cell_study({});
  study.scenarios.front().parameters = {{"sigma", 0.1}};
  EXPECT_THROW(summary_csv(study, summarize({}, 1, 1, 0)), std::logic_error);
  study.scenarios.front().parameters = {{"rom_deg", 30.0}};
  EXPECT_NO_THROW(summary_csv(study, summarize({}, 1, 1, 0)));
}

}  // namespace
}  // namespace arcid::exp
