#include "arcid/experiments/records.hpp"

#include <cmath>

namespace arcid::exp {
namespace {

MetricSummary magnitude(const std::vector<double>& converged, int failures) {
  return {describe_with_failures(converged, failures), describe(converged)};
}

MetricSummary signed_metric(const std::vector<double>& converged, int failures) {
  MetricSummary m{describe(std::vector<double>{}), describe(converged)};
  if (failures == 0) m.all = m.converged;
  m.all.count = m.converged.count + failures;
  return m;
}

}  // namespace

std::vector<SummaryRow> summarize(const std::vector<TrialRecord>& records, int n_scenarios,
                                  int n_methods, std::size_t n_extra) {
  struct Columns {
    std::vector<double> center, radius, abs_radius, q, angle, distance;
    std::array<std::vector<double>, kMaxKcrParameters> kcr_ratio;
    std::vector<std::vector<double>> extra;
    int trials = 0, failures = 0;
    double iterations = 0.0;
  };
  std::vector<Columns> cells(static_cast<std::size_t>(n_scenarios * n_methods));
  for (auto& c : cells) c.extra.resize(n_extra);
  const auto keep = [](std::vector<double>& column, double v) {
    if (std::isfinite(v)) column.push_back(v);
  };
  for (const TrialRecord& r : records) {
    Columns& c = cells[static_cast<std::size_t>(r.scenario * n_methods + r.method)];
    ++c.trials;
    c.iterations += r.iterations;
    if (r.failed) {
      ++c.failures;
      continue;
    }
    keep(c.center, r.center_error);
    keep(c.radius, r.radius_error);
    keep(c.abs_radius, std::abs(r.radius_error));
    keep(c.q, r.q);
    keep(c.angle, r.axis_angle_deg);
    keep(c.distance, r.axis_distance);
    for (int k = 0; k < kMaxKcrParameters; ++k) keep(c.kcr_ratio[k], r.kcr_ratio[k]);
    for (std::size_t k = 0; k < n_extra && k < r.extra.size(); ++k) keep(c.extra[k], r.extra[k]);
  }
  std::vector<SummaryRow> rows;
  for (int s = 0; s < n_scenarios; ++s) {
    for (int m = 0; m < n_methods; ++m) {
      const Columns& c = cells[static_cast<std::size_t>(s * n_methods + m)];
      if (c.trials == 0) continue;
      SummaryRow row;
      row.scenario = s;
      row.method = m;
      row.trials = c.trials;
      row.failures = c.failures;
      row.mean_iterations = c.iterations / c.trials;
      const int f = c.failures;
      row.center_error = magnitude(c.center, f);
      row.radius_error = signed_metric(c.radius, f);
      row.abs_radius_error = magnitude(c.abs_radius, f);
      row.q = magnitude(c.q, f);
      row.axis_angle_deg = magnitude(c.angle, f);
      row.axis_distance = magnitude(c.distance, f);
      for (int k = 0; k < kMaxKcrParameters; ++k) row.kcr_ratio[k] = magnitude(c.kcr_ratio[k], f);
      for (const auto& e : c.extra) row.extra.push_back(magnitude(e, f));
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

}  // namespace arcid::exp
