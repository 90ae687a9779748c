// The adversarial corpus's expectations, pinned: loosening one (a larger tolerance, a weaker
// outcome, a new exception) must need a change here, reviewed beside docs/adversarial.md. The
// table is every case's default, non-geometric, plane and override expectation, with the large
// case at 10³ points (its noisy tolerances scale with the KCR of its points).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "arcid/experiments/adversarial_corpus.hpp"

namespace arcid::exp {
namespace {

struct Pinned {
  std::string family, name;
  Expected outcome;
  double center, radius, normal, fit;
};

const std::vector<Pinned>& pinned() {
  static const std::vector<Pinned> table{
      {"circle2", "empty", Expected::too_few_points, 0, 0, 0, 0},
      {"circle2", "one_point", Expected::too_few_points, 0, 0, 0, 0},
      {"circle2", "two_points", Expected::too_few_points, 0, 0, 0, 0},
      {"circle2", "three_points", Expected::correct, 1.0000000000000001e-09, 1.0000000000000001e-09, 1.0000000000000001e-09, 0},
      {"circle2", "nan_x", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle2", "nan_y", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle2", "inf_x", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle2", "minus_inf_y", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle2", "all_equal", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle2", "all_equal_to_ulps", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle2", "duplicates", Expected::correct, 3.0000000000000004e-09, 3.0000000000000004e-09, 1.0000000000000001e-09, 0},
      {"circle2", "duplicate_pair", Expected::fits_or_fail, 0, 0, 0, 5.0000000000000001e-09},
      {"circle2", "collinear", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle2", "collinear_tilted", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle2", "nearly_collinear", Expected::correct_or_fail, 250000000, 250000000, 0, 0},
      {"circle2", "radius_1e6", Expected::correct, 0.001, 0.001, 1.0000000000000001e-09, 0},
      {"circle2", "radius_1e-6", Expected::correct, 1.0000000000000001e-15, 1.0000000000000001e-15, 1.0000000000000001e-09, 0},
      {"circle2", "offset_1e7", Expected::correct, 9.9999999999999995e-08, 9.9999999999999995e-08, 9.9999999999999995e-08, 0},
      {"circle2", "arc_1deg", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"circle2", "arc_5deg", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"circle2", "arc_5deg_noisy", Expected::correct, 0.62979486728192347, 0.62955487591170178, 1.788854381999832e-05, 0},
      {"circle2", "point_at_centre", Expected::no_worse_than_truth, 0, 0, 0, 0},
      {"circle2/non_geometric", "point_at_centre", Expected::finite, 0, 0, 0, 0},
      {"circle2", "large_n", Expected::correct, 0.00050596442562694062, 0.00025298221281347036, 0.00012649110640673518, 0},
      {"circle2", "magnitude_1e150", Expected::correct, 1e+141, 1e+141, 1.0000000000000001e-09, 0},
      {"circle2", "magnitude_1e-150", Expected::correct, 1.0000000000000001e-159, 1.0000000000000001e-159, 1.0000000000000001e-09, 0},
      {"circle2", "magnitude_1e300", Expected::correct, 1.0000000000000001e+291, 1.0000000000000001e+291, 1.0000000000000001e-09, 0},
      {"circle2", "magnitude_1e-300", Expected::correct, 1.0000000000000019e-309, 1.0000000000000019e-309, 1.0000000000000001e-09, 0},
      {"circle2", "w_example", Expected::correct, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"circle2/non_geometric", "w_example", Expected::finite, 0, 0, 0, 0},
      {"circle3", "empty", Expected::too_few_points, 0, 0, 0, 0},
      {"plane", "empty", Expected::too_few_points, 0, 0, 0, 0},
      {"circle3", "one_point", Expected::too_few_points, 0, 0, 0, 0},
      {"plane", "one_point", Expected::too_few_points, 0, 0, 0, 0},
      {"circle3", "two_points", Expected::too_few_points, 0, 0, 0, 0},
      {"plane", "two_points", Expected::too_few_points, 0, 0, 0, 0},
      {"circle3", "three_points", Expected::correct, 1.0000000000000001e-09, 1.0000000000000001e-09, 1.0000000000000001e-09, 0},
      {"plane", "three_points", Expected::correct, 1.0000000000000001e-09, 1.0000000000000001e-09, 1.0000000000000001e-09, 0},
      {"circle3", "nan_x", Expected::non_finite_input, 0, 0, 0, 0},
      {"plane", "nan_x", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle3", "nan_y", Expected::non_finite_input, 0, 0, 0, 0},
      {"plane", "nan_y", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle3", "inf_x", Expected::non_finite_input, 0, 0, 0, 0},
      {"plane", "inf_x", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle3", "minus_inf_y", Expected::non_finite_input, 0, 0, 0, 0},
      {"plane", "minus_inf_y", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle3", "all_equal", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "all_equal", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "all_equal_to_ulps", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "all_equal_to_ulps", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "duplicates", Expected::correct, 3.0000000000000004e-09, 3.0000000000000004e-09, 1.0000000000000001e-09, 0},
      {"plane", "duplicates", Expected::correct, 3.0000000000000004e-09, 3.0000000000000004e-09, 1.0000000000000001e-09, 0},
      {"circle3", "duplicate_pair", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "duplicate_pair", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "collinear", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "collinear", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "collinear_tilted", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "collinear_tilted", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "nearly_collinear", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "nearly_collinear", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "radius_1e6", Expected::correct, 0.001, 0.001, 1.0000000000000001e-09, 0},
      {"plane", "radius_1e6", Expected::correct, 0.001, 0.001, 1.0000000000000001e-09, 0},
      {"circle3", "radius_1e-6", Expected::correct, 1.0000000000000001e-15, 1.0000000000000001e-15, 1.0000000000000001e-09, 0},
      {"plane", "radius_1e-6", Expected::correct, 1.0000000000000001e-15, 1.0000000000000001e-15, 1.0000000000000001e-09, 0},
      {"circle3", "offset_1e7", Expected::correct, 9.9999999999999995e-08, 9.9999999999999995e-08, 9.9999999999999995e-08, 0},
      {"plane", "offset_1e7", Expected::correct, 9.9999999999999995e-08, 1.0000000000000001e-09, 9.9999999999999995e-08, 0},
      {"circle3", "arc_1deg", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"plane", "arc_1deg", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"circle3", "arc_5deg", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"plane", "arc_5deg", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"circle3", "arc_5deg_noisy", Expected::correct, 0.62979486728192347, 0.62955487591170178, 1.788854381999832e-05, 0},
      {"plane", "arc_5deg_noisy", Expected::correct, 0.62979486728192347, 1e-08, 1.788854381999832e-05, 0},
      {"circle3", "point_at_centre", Expected::no_worse_than_truth, 0, 0, 0, 0},
      {"circle3/non_geometric", "point_at_centre", Expected::finite, 0, 0, 0, 0},
      {"plane", "point_at_centre", Expected::correct, 3.0000000000000004e-09, 3.0000000000000004e-09, 1.0000000000000001e-09, 0},
      {"circle3", "large_n", Expected::correct, 0.00050596442562694062, 0.00025298221281347036, 0.00012649110640673518, 0},
      {"plane", "large_n", Expected::correct, 0.00050596442562694062, 2.0000000000000001e-09, 0.00012649110640673518, 0},
      {"circle3", "magnitude_1e150", Expected::correct, 1e+141, 1e+141, 1.0000000000000001e-09, 0},
      {"plane", "magnitude_1e150", Expected::correct, 1e+141, 1e+141, 1.0000000000000001e-09, 0},
      {"circle3", "magnitude_1e-150", Expected::correct, 1.0000000000000001e-159, 1.0000000000000001e-159, 1.0000000000000001e-09, 0},
      {"plane", "magnitude_1e-150", Expected::correct, 1.0000000000000001e-159, 1.0000000000000001e-159, 1.0000000000000001e-09, 0},
      {"circle3", "magnitude_1e300", Expected::correct, 1.0000000000000001e+291, 1.0000000000000001e+291, 1.0000000000000001e-09, 0},
      {"plane", "magnitude_1e300", Expected::correct, 1.0000000000000001e+291, 1.0000000000000001e+291, 1.0000000000000001e-09, 0},
      {"circle3", "magnitude_1e-300", Expected::correct, 1.0000000000000019e-309, 1.0000000000000019e-309, 1.0000000000000001e-09, 0},
      {"plane", "magnitude_1e-300", Expected::correct, 1.0000000000000019e-309, 1.0000000000000019e-309, 1.0000000000000001e-09, 0},
      {"circle3", "w_example", Expected::correct, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"circle3/non_geometric", "w_example", Expected::finite, 0, 0, 0, 0},
      {"plane", "w_example", Expected::correct, 1e-08, 1e-08, 1.0000000000000001e-09, 0},
      {"circle3", "collinear_3d", Expected::degenerate_input, 0, 0, 0, 0},
      {"plane", "collinear_3d", Expected::degenerate_input, 0, 0, 0, 0},
      {"circle3", "nan_z", Expected::non_finite_input, 0, 0, 0, 0},
      {"plane", "nan_z", Expected::non_finite_input, 0, 0, 0, 0},
      {"circle3", "non_coplanar_noise", Expected::correct, 0.083231869118700633, 0.066714017035085588, 0.0042163702135578395, 0},
      {"plane", "non_coplanar_noise", Expected::correct, 0.012649110640673518, 0.066714017035085588, 0.0042163702135578395, 0},
      {"circle3", "scattered_3d", Expected::finite, 0, 0, 0, 0},
      {"plane", "scattered_3d", Expected::finite, 0, 0, 0, 0},
      {"override/lm", "w_example", Expected::correct_or_fail, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"override/trust-region", "w_example", Expected::correct_or_fail, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"override/landau", "w_example", Expected::correct_or_fail, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"override/lm:kasa-start", "w_example", Expected::correct_or_fail, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"override/trust-region:dogleg", "w_example", Expected::correct_or_fail, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"override/landau:accelerated", "w_example", Expected::correct_or_fail, 0.050000000000000003, 0.050000000000000003, 1.0000000000000001e-09, 0},
      {"override/kasa", "arc_5deg_noisy", Expected::finite, 0, 0, 0, 0},
      {"override/thomas", "arc_5deg_noisy", Expected::finite, 0, 0, 0, 0},
      {"override/constrained", "arc_5deg_noisy", Expected::finite, 0, 0, 0, 0},
  };
  return table;
}

std::vector<Pinned> current() {
  std::vector<Pinned> out;
  const auto add = [&](const std::string& family, const std::string& name, const Expectation& e) {
    out.push_back({family, name, e.outcome, e.center_tolerance, e.radius_tolerance,
                   e.normal_tolerance, e.fit_tolerance});
  };
  for (const auto& c : circle2_corpus({.large_points = 1000, .only = {}})) {
    add("circle2", c.name, c.expect);
    if (c.non_geometric) add("circle2/non_geometric", c.name, *c.non_geometric);
  }
  for (const auto& c : circle3_corpus({.large_points = 1000, .only = {}})) {
    add("circle3", c.name, c.circle);
    if (c.non_geometric) add("circle3/non_geometric", c.name, *c.non_geometric);
    add("plane", c.name, c.plane);
  }
  for (const auto& o : expectation_overrides()) {
    add("override/" + std::string(o.method), std::string(o.case_name), o.expectation);
  }
  return out;
}

TEST(AdversarialExpectations, AreThePinnedOnes) {
  const std::vector<Pinned> now = current();
  ASSERT_EQ(now.size(), pinned().size()) << "a case or an exception was added or removed";
  // Relative 1e-9: the noisy cases' tolerances come from a KCR computed in floating point.
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  for (std::size_t k = 0; k < now.size(); ++k) {
    const Pinned &a = now[k], &b = pinned()[k];
    SCOPED_TRACE(b.family + " " + b.name);
    EXPECT_EQ(a.family + " " + a.name, b.family + " " + b.name);
    EXPECT_EQ(to_string(a.outcome), to_string(b.outcome));
    EXPECT_TRUE(same(a.center, b.center)) << a.center << " vs " << b.center;
    EXPECT_TRUE(same(a.radius, b.radius)) << a.radius << " vs " << b.radius;
    EXPECT_TRUE(same(a.normal, b.normal)) << a.normal << " vs " << b.normal;
    EXPECT_TRUE(same(a.fit, b.fit)) << a.fit << " vs " << b.fit;
  }
}

}  // namespace
}  // namespace arcid::exp
