#include "arcid/experiments/records.hpp"

#include <cmath>

namespace arcid::exp {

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
      row.center_error = describe(c.center);
      row.radius_error = describe(c.radius);
      row.abs_radius_error = describe(c.abs_radius);
      row.q = describe(c.q);
      row.axis_angle_deg = describe(c.angle);
      row.axis_distance = describe(c.distance);
      for (int k = 0; k < kMaxKcrParameters; ++k) row.kcr_ratio[k] = describe(c.kcr_ratio[k]);
      for (const auto& e : c.extra) row.extra.push_back(describe(e));
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

}  // namespace arcid::exp
