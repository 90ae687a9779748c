#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/ankle/workspace.hpp"

namespace arcid {
namespace {

// The compass search stops at steps of 1e-6°; near an extreme on a smooth function the value
// is then within ~1e-6 of the optimum (first order on the boundary, second order inside).
constexpr double kRefined = 1e-5;

void expect_ranges_near(const PositionRanges& a, const PositionRanges& b, double tol) {
  EXPECT_NEAR(a.x.lo, b.x.lo, tol);
  EXPECT_NEAR(a.x.hi, b.x.hi, tol);
  EXPECT_NEAR(a.y.lo, b.y.lo, tol);
  EXPECT_NEAR(a.y.hi, b.y.hi, tol);
  EXPECT_NEAR(a.z.lo, b.z.lo, tol);
  EXPECT_NEAR(a.z.hi, b.z.hi, tol);
}

TEST(AnkleWorkspace, Table1WithinTheStatedTolerance) {
  // docs/kinematics.md §1.3: the model reproduces Table 1 to 1.4 mm (inputs rounded to 0.1 mm).
  const PositionRanges t1 = pf_position_ranges(AnkleModel{});
  expect_ranges_near(t1, seed_ankle_workspace().table1, 1.45);
}

TEST(AnkleWorkspace, Table1PerEntryAtTheModelsPrecision) {
  // Each entry pinned to what the model computes, at the refinement's precision (kRefined), and
  // its difference from the seed stated entry by entry: the blanket 1.45 mm above is the largest
  // of them (Y max), the others are far smaller, and a change that moved one by 0.1 mm would pass
  // the blanket check.
  const PositionRanges t1 = pf_position_ranges(AnkleModel{});
  const PositionRanges seed = seed_ankle_workspace().table1;
  const double model[6] = {-32.506929837, 22.254361290, -20.043377282,
                           23.403756619,  -3.051478278, 13.979336110};
  const double got[6] = {t1.x.lo, t1.x.hi, t1.y.lo, t1.y.hi, t1.z.lo, t1.z.hi};
  const double published[6] = {seed.x.lo, seed.x.hi, seed.y.lo,
                               seed.y.hi, seed.z.lo, seed.z.hi};
  // Model − seed, mm (the seed's inputs are rounded to 0.1 mm; docs/kinematics.md §1.3).
  const double difference[6] = {0.993, -0.146, -0.443, 1.404, -0.251, -0.421};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(got[k], model[k], kRefined) << "entry " << k;
    EXPECT_NEAR(got[k] - published[k], difference[k], 0.0005) << "entry " << k;
  }
}

TEST(AnkleWorkspace, Table2WithinItsRounding) {
  // docs/kinematics.md §1.2: model − Table 2 ≤ 0.005° (the table has two decimals).
  const OrientationRanges t2 = foot_orientation_ranges(AnkleModel{});
  const OrientationRanges s = seed_ankle_workspace().table2;
  EXPECT_NEAR(t2.roll.lo, s.roll.lo, 0.005);
  EXPECT_NEAR(t2.roll.hi, s.roll.hi, 0.005);
  EXPECT_NEAR(t2.pitch.lo, s.pitch.lo, 0.005);
  EXPECT_NEAR(t2.pitch.hi, s.pitch.hi, 0.005);
  EXPECT_NEAR(t2.yaw.lo, s.yaw.lo, 0.005);
  EXPECT_NEAR(t2.yaw.hi, s.yaw.hi, 0.005);
}

TEST(AnkleWorkspace, RefinementFromACoarseGridFindsTheFineGridExtremes) {
  const AnkleModel model;
  WorkspaceOptions coarse;
  coarse.input_step_deg = 10.0;
  WorkspaceOptions coarse_unrefined = coarse;
  coarse_unrefined.refine = false;
  const PositionRanges fine = pf_position_ranges(model);
  expect_ranges_near(pf_position_ranges(model, coarse), fine, kRefined);
  // Without refinement the 10° grid misses the extremes that lie between its nodes (the Y and
  // Z extremes are not at corners of the input box), so the refinement did the work.
  const PositionRanges rough = pf_position_ranges(model, coarse_unrefined);
  const double missed =
      std::max({rough.x.lo - fine.x.lo, fine.x.hi - rough.x.hi, rough.y.lo - fine.y.lo,
                fine.y.hi - rough.y.hi, rough.z.lo - fine.z.lo, fine.z.hi - rough.z.hi});
  EXPECT_GT(missed, 100 * kRefined);
}

TEST(AnkleWorkspace, PerturbAxesMovesTheAnatomicalAngles) {
  const AnkleParameters nominal = AnkleParameters::dul_johnson();
  const AnkleParameters same = perturb_axes(nominal, {0, 0, 0, 0});
  EXPECT_LT((same.uaj_direction - nominal.uaj_direction).norm(), 1e-15);
  EXPECT_LT((same.stj_direction - nominal.stj_direction).norm(), 1e-15);
  const AnkleParameters moved = perturb_axes(nominal, {3, 0, -5, 0});
  const auto tilt = [](const Eigen::Vector3d& u) { return std::asin(u.x()) / kRadiansPerDegree; };
  EXPECT_NEAR(tilt(moved.uaj_direction) - tilt(nominal.uaj_direction), 3.0, 1e-12);
  EXPECT_NEAR(tilt(moved.stj_direction) - tilt(nominal.stj_direction), -5.0, 1e-12);
  EXPECT_NEAR(moved.uaj_direction.norm(), 1.0, 1e-15);
  // The transverse angles are unchanged by a pure tilt.
  const auto rot = [](const Eigen::Vector3d& u) { return std::atan2(u.y(), -u.z()); };
  EXPECT_NEAR(rot(moved.uaj_direction), rot(nominal.uaj_direction), 1e-12);
}

TEST(AnkleWorkspace, EachOffsetMovesItsOwnAngleOnly) {
  // The four angles of ankle_workspace.hpp, read back from the directions: UAJ tilt t and
  // rotation φ, STJ elevation e and deviation ψ (degrees). Offset k alone moves angle k by its
  // value in degrees and leaves the other three.
  const auto angles = [](const AnkleParameters& p) {
    const Eigen::Vector3d& u = p.uaj_direction;
    const Eigen::Vector3d& v = p.stj_direction;
    return std::array<double, 4>{std::asin(u.x()) / kRadiansPerDegree,
                                 std::atan2(u.y(), -u.z()) / kRadiansPerDegree,
                                 std::asin(v.x()) / kRadiansPerDegree,
                                 std::atan2(v.z(), v.y()) / kRadiansPerDegree};
  };
  const AnkleParameters nominal = AnkleParameters::dul_johnson();
  const std::array<double, 4> before = angles(nominal);
  for (std::size_t k = 0; k < 4; ++k) {
    std::array<double, 4> offsets{0, 0, 0, 0};
    offsets[k] = 2.5;
    const std::array<double, 4> after = angles(perturb_axes(nominal, offsets));
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_NEAR(after[j] - before[j], j == k ? 2.5 : 0.0, 1e-12) << "offset " << k << ", angle "
                                                                   << j;
    }
  }
}

TEST(AnkleWorkspace, Table3ContainsTable1AndCollapsesToItWithoutUncertainty) {
  const AnkleParameters nominal = AnkleParameters::dul_johnson();
  const PositionRanges t1 = pf_position_ranges(AnkleModel(nominal));
  const PositionRanges t3 = extended_pf_position_ranges(nominal);
  EXPECT_LE(t3.x.lo, t1.x.lo);
  EXPECT_GE(t3.x.hi, t1.x.hi);
  EXPECT_LE(t3.y.lo, t1.y.lo);
  EXPECT_GE(t3.y.hi, t1.y.hi);
  EXPECT_LE(t3.z.lo, t1.z.lo);
  EXPECT_GE(t3.z.hi, t1.z.hi);
  EXPECT_GT(t3.y.hi - t3.y.lo, t1.y.hi - t1.y.lo + 1.0);  // the uncertainty matters
  WorkspaceOptions none;
  none.uncertainty = AnkleUncertainty::isman_inman(0.0);
  expect_ranges_near(extended_pf_position_ranges(nominal, none), t1, kRefined);
}

TEST(AnkleWorkspace, SeedTable3IsOutsideAnyAxisDirectionUncertainty) {
  // With a point of each axis fixed, P_f moves at most by the two chords
  // 2·r·sin(θmax/2), whatever the directions: far less than the seed's 67.6 mm.
  const AnkleParameters p = AnkleParameters::dul_johnson();
  const double bound = 2 * p.uaj_point_from_pf.norm() * std::sin(40.0 / 2 * kRadiansPerDegree) +
                       2 * p.stj_point_from_pf.norm() * std::sin(20.0 / 2 * kRadiansPerDegree);
  EXPECT_NEAR(bound, 42.8, 0.05);
  WorkspaceOptions wide;
  wide.uncertainty = AnkleUncertainty::isman_inman(3.0);
  const PositionRanges t3 = extended_pf_position_ranges(p, wide);
  for (double v : {t3.x.lo, t3.x.hi, t3.y.lo, t3.y.hi, t3.z.lo, t3.z.hi}) {
    EXPECT_LE(std::abs(v), bound);
  }
  const AnkleWorkspace seed = seed_ankle_workspace();
  EXPECT_GT(std::abs(seed.table3.x.lo), bound);
  // The seed's extended Y range does not contain its own nominal Y range.
  EXPECT_GT(seed.table3.y.lo, seed.table1.y.lo);
}

TEST(AnkleWorkspace, LeftFootMirrorsTheMedialAxis) {
  AnkleParameters left = AnkleParameters::dul_johnson();
  left.side = FootSide::left;
  const PositionRanges r = pf_position_ranges(AnkleModel{});
  const PositionRanges l = pf_position_ranges(AnkleModel(left));
  EXPECT_NEAR(l.x.lo, r.x.lo, kRefined);
  EXPECT_NEAR(l.x.hi, r.x.hi, kRefined);
  EXPECT_NEAR(l.y.lo, -r.y.hi, kRefined);
  EXPECT_NEAR(l.y.hi, -r.y.lo, kRefined);
  EXPECT_NEAR(l.z.lo, r.z.lo, kRefined);
}

TEST(AnkleWorkspace, AxisAngles) {
  WorkspaceOptions cheap;  // the angles do not depend on the sampling
  cheap.uncertainty_levels = 2;
  cheap.uncertain_input_step_deg = 40.0;
  const AnkleWorkspace w = compute_ankle_workspace(AnkleParameters::dul_johnson(), cheap);
  EXPECT_NEAR(w.knee_uaj_deg, 38.23, 0.01);
  EXPECT_NEAR(w.uaj_stj_deg, 60.21, 0.01);
}

TEST(AnkleWorkspace, UncertaintyIsIsmanAndInmansStandardDeviations) {
  // Isman & Inman (1969): UAJ 80° ± 4° to the tibia, 84° ± 7° to the foot's axis; STJ elevation
  // 41° ± 9°, deviation 23° ± 11°. k scales every half-width.
  const AnkleUncertainty one = AnkleUncertainty::isman_inman();
  EXPECT_EQ(one.uaj_tilt, 4.0);
  EXPECT_EQ(one.uaj_rotation, 7.0);
  EXPECT_EQ(one.stj_elevation, 9.0);
  EXPECT_EQ(one.stj_deviation, 11.0);
  const AnkleUncertainty two = AnkleUncertainty::isman_inman(2.5);
  EXPECT_EQ(two.uaj_tilt, 10.0);
  EXPECT_EQ(two.uaj_rotation, 17.5);
  EXPECT_EQ(two.stj_elevation, 22.5);
  EXPECT_EQ(two.stj_deviation, 27.5);
}

// Table 3 one uncertain angle at a time, against brute force: the union over the angle's corner
// and interior levels of the refined Table 1 ranges of the perturbed model. The 6-D search may
// only find more extreme values (it refines the angle too), and no more than the brute force's
// level spacing allows: measured ≤ 2.3e-4 mm, bound 5e-3 mm. A wrong offset or degrees read as
// radians move an entry by 0.3-1.2 mm.
TEST(AnkleWorkspace, Table3PerUncertainAngleAgainstBruteForce) {
  const AnkleParameters nominal = AnkleParameters::dul_johnson();
  const AnkleUncertainty full = AnkleUncertainty::isman_inman();
  const std::array<double, 4> half_widths{full.uaj_tilt, full.uaj_rotation, full.stj_elevation,
                                          full.stj_deviation};
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE("uncertain angle " + std::to_string(k));
    WorkspaceOptions one;
    one.uncertainty = AnkleUncertainty::isman_inman(0.0);
    double* widths[] = {&one.uncertainty.uaj_tilt, &one.uncertainty.uaj_rotation,
                        &one.uncertainty.stj_elevation, &one.uncertainty.stj_deviation};
    *widths[k] = half_widths[k];
    const PositionRanges t3 = extended_pf_position_ranges(nominal, one);
    PositionRanges brute = pf_position_ranges(AnkleModel(nominal));
    for (int level = -4; level <= 4; ++level) {
      std::array<double, 4> offsets{0, 0, 0, 0};
      offsets[k] = half_widths[k] * level / 4.0;
      const PositionRanges r = pf_position_ranges(AnkleModel(perturb_axes(nominal, offsets)));
      brute.x = {std::min(brute.x.lo, r.x.lo), std::max(brute.x.hi, r.x.hi)};
      brute.y = {std::min(brute.y.lo, r.y.lo), std::max(brute.y.hi, r.y.hi)};
      brute.z = {std::min(brute.z.lo, r.z.lo), std::max(brute.z.hi, r.z.hi)};
    }
    const auto expect_extreme = [](double search, double grid, bool is_min, const char* what) {
      // At least as extreme as the brute force (less a refinement step), at most 5e-3 mm more.
      const double beyond = is_min ? grid - search : search - grid;
      EXPECT_GE(beyond, -kRefined) << what;
      EXPECT_LE(beyond, 5e-3) << what;
    };
    expect_extreme(t3.x.lo, brute.x.lo, true, "x min");
    expect_extreme(t3.x.hi, brute.x.hi, false, "x max");
    expect_extreme(t3.y.lo, brute.y.lo, true, "y min");
    expect_extreme(t3.y.hi, brute.y.hi, false, "y max");
    expect_extreme(t3.z.lo, brute.z.lo, true, "z min");
    expect_extreme(t3.z.hi, brute.z.hi, false, "z max");
  }
}

}  // namespace
}  // namespace arcid
