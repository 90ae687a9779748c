#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "arcid/core/units.hpp"
#include "arcid/experiments/axis_methods.hpp"
#include "arcid/fitters/two_axis_identification.hpp"

namespace arcid::exp {
namespace {

AxisMethodsCell baseline() { return axis_methods_cells(false).front(); }

AxisMethodsCell exact(AxisMethodsCell cell) {
  cell.errors.noise = gen::NoiseModel::none();
  return cell;
}

// Equal values, NaN equal to NaN (a failed method's metrics).
bool same_value(double a, double b) { return std::isnan(a) ? std::isnan(b) : a == b; }

bool same(const MarkerTrajectories& a, const MarkerTrajectories& b) {
  return a.names == b.names && a.positions.cols() == b.positions.cols() &&
         (a.positions.array() == b.positions.array()).all();
}

TEST(AxisMethodsExperiment, GridsHaveUniqueCellsAndTheBaselineFirst) {
  const auto grid = axis_methods_cells(false);
  EXPECT_EQ(grid.size(), 20u);
  std::set<std::string> names;
  for (const auto& c : grid) names.insert(c.scenario.name);
  EXPECT_EQ(names.size(), grid.size());
  EXPECT_EQ(grid.front().motion.dp_rom_deg, 40.0);
  EXPECT_EQ(grid.front().errors.noise.sigma, 0.4);
  EXPECT_EQ(axis_methods_cells(true).size(), 5u * 3 * 4 * 3 * 2 * 4 * 3);
}

TEST(AxisMethodsExperiment, EveryMethodSeesTheSameTrial) {
  // Low noise keeps the iterative methods short; what is checked does not depend on σ.
  AxisMethodsCell cell = baseline();
  cell.errors.noise = gen::NoiseModel::gaussian(0.01);
  const AxisMethodsTrial a = make_axis_methods_trial(cell, 9, 4);
  const AxisMethodsTrial b = make_axis_methods_trial(cell, 9, 4);
  for (const auto& [x, y] :
       {std::pair{&a.dp, &b.dp}, std::pair{&a.ie, &b.ie}, std::pair{&a.combined, &b.combined}}) {
    EXPECT_TRUE(same(x->p8, y->p8));
    EXPECT_TRUE(same(x->plate, y->plate));
    EXPECT_TRUE(same(x->shank, y->shank));
  }
  // The P8 trajectory every arc and /P8 method gets is the session's digitized arc.
  ASSERT_EQ(a.ie.p8.frames(), a.session.ie_arc.points.cols());
  for (int f = 0; f < a.ie.p8.frames(); ++f) {
    EXPECT_TRUE((a.ie.p8.at(f, 0).array() == a.session.ie_arc.points.col(f).array()).all());
  }
  // Methods do not disturb one another: the same records in forward and reverse order.
  const auto methods = axis_contenders();
  std::vector<TrialRecord> forward(methods.size()), reverse(methods.size());
  for (std::size_t m = 0; m < methods.size(); ++m) identify_axes(methods[m], a, false, forward[m]);
  for (std::size_t m = methods.size(); m-- > 0;) identify_axes(methods[m], a, false, reverse[m]);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    SCOPED_TRACE(methods[m].label);
    EXPECT_EQ(forward[m].failed, reverse[m].failed);
    EXPECT_EQ(forward[m].status, reverse[m].status);
    EXPECT_TRUE(same_value(forward[m].axis_angle_deg, reverse[m].axis_angle_deg));
    ASSERT_EQ(forward[m].extra.size(), reverse[m].extra.size());
    for (std::size_t k = 0; k < forward[m].extra.size(); ++k) {
      EXPECT_TRUE(same_value(forward[m].extra[k], reverse[m].extra[k]));
    }
  }
}

// The arc reference inside the experiment is the identification study's svd+geometric3d on the
// same digitized points: the experiment's plumbing and truth agree with the established study.
TEST(AxisMethodsExperiment, ArcReferenceMatchesTheTwoAxisIdentification) {
  const AxisMethodsCell cell = baseline();
  const AxisMethodsTrial t = make_axis_methods_trial(cell, 3, 1);
  // Default options: the svd plane and geometric3d.
  const TwoAxisIdentification id =
      identify_two_axes(t.session.dp_arc.points, t.session.ie_arc.points);
  ASSERT_TRUE(id.summary.ok());
  TrialRecord r;
  identify_axes(axis_contenders().front(), t, false, r);
  ASSERT_FALSE(r.failed);
  // Both are orthogonal-distance circles from the same start; 1e-6° is far above their
  // convergence tolerance and far below the 5° errors of the cell.
  EXPECT_NEAR(
      r.axis_angle_deg,
      angle_between_lines(id.stj.axis.direction, t.isolated.stj.direction) * kDegreesPerRadian,
      1e-6);
  EXPECT_NEAR(
      r.extra[0],
      angle_between_lines(id.uaj.axis.direction, t.isolated.uaj.direction) * kDegreesPerRadian,
      1e-6);
}

// On exact data every method recovers both axes: the truths (lab frame of the first pose, the
// STJ where the circumduction starts) are the ones the methods estimate.
TEST(AxisMethodsExperiment, ExactDataGivesExactAxesForEveryMethod) {
  AxisMethodsCell still = exact(baseline());
  AxisMethodsCell moving = still;  // a moving shank, compensated by the shank plate
  moving.errors.shank_rotation_deg = 8.0;
  moving.errors.shank_translation_mm = 8.0;
  moving.proximal = true;
  for (const AxisMethodsCell* cell : {&still, &moving}) {
    const AxisMethodsTrial t = make_axis_methods_trial(*cell, 5, 0);
    for (const auto& m : axis_contenders()) {
      SCOPED_TRACE(m.label + (cell->proximal ? " with shank plate" : ""));
      TrialRecord r;
      identify_axes(m, t, cell->proximal, r);
      ASSERT_FALSE(r.failed);
      // Directions in degrees and distances in mm on points ~100-300 mm from the axes: the
      // methods reach ~1e-9 relative; 1e-6 leaves room for the iterative ones' tolerances.
      EXPECT_LT(r.axis_angle_deg, 1e-6);
      EXPECT_LT(r.extra[0], 1e-6);
      EXPECT_LT(r.axis_distance, 1e-6);
      EXPECT_LT(r.extra[1], 1e-6);
      EXPECT_LT(r.extra[2], 1e-6);
    }
  }
}

TEST(AxisMethodsExperiment, UncompensatedShankMotionBiasesEveryMethod) {
  AxisMethodsCell cell = exact(baseline());
  cell.errors.shank_rotation_deg = 8.0;
  cell.errors.shank_translation_mm = 8.0;
  const AxisMethodsTrial t = make_axis_methods_trial(cell, 5, 0);
  for (const auto& m : axis_contenders()) {
    SCOPED_TRACE(m.label);
    TrialRecord r;
    identify_axes(m, t, false, r);
    if (!r.failed) {
      EXPECT_GT(r.axis_angle_deg + r.extra[0], 0.1);
    }
  }
}

}  // namespace
}  // namespace arcid::exp
