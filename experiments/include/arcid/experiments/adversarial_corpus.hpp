// The adversarial corpus: inputs chosen to break fitters — empty and tiny inputs, NaN
// and Inf, coincident, duplicated and collinear points, extreme radii, offsets and magnitudes,
// tiny arcs, a point at the centre, 10⁶ points, Chernov's W example — each with the outcome every
// method must deliver. Defined once here; the `adversarial` experiment tabulates it and
// tests/experiments/test_adversarial.cpp asserts it for every registered method.
//
// Units: each case's own (the points and its truth share them); angles in radians unless a name
// says _deg. Tolerances are absolute, in the case's units.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arcid/core/markers.hpp"
#include "arcid/fitters/axis_method.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid::exp {

// What a method must return on a case.
enum class Expected {
  too_few_points,       // exactly this status, no output
  non_finite_input,     // exactly this status, no output
  degenerate_input,     // exactly this status, no output
  correct,              // status ok, centre and radius (and normal) within tolerance of the truth
  correct_or_fail,      // `correct`, or a failure status (degenerate/numerical) with no output
  fits_or_fail,         // ok with rms distance to the points ≤ fit_tolerance, or a failure status
  no_worse_than_truth,  // ok, and Σ distance² no larger than the truth's (a geometric minimiser)
  finite,               // any status; when an output is written it is finite (no more promised)
};
std::string_view to_string(Expected expected);

struct Expectation {
  Expected outcome = Expected::correct;
  double center_tolerance = 0;  // |ĉ − c|
  double radius_tolerance = 0;  // |R̂ − R|
  double normal_tolerance = 0;  // angle between normals (rad), 3D only
  double fit_tolerance = 0;     // rms distance of the points to the fitted circle (fits_or_fail)
  std::string_view why;         // one line: why this case/method expects this
};

// A documented exception to a case's expectation for one method: a 2D method's name (it also
// applies to projected:<name> on the case embedded in 3D) or a 3D circle method's.
struct ExpectationOverride {
  std::string_view case_name;
  std::string_view method;
  Expectation expectation;
};

struct AdversarialCase2 {
  std::string name;
  std::string description;
  Eigen::Matrix2Xd points;
  Circle2 truth;       // NaN when the case has no true circle
  double scale = 1;    // characteristic length of the case (used to embed it in 3D)
  Expectation expect;  // every method's, unless overridden
  // For methods that do not minimise the geometric distance (Circle2Method::geometric_minimum
  // false) where that changes the promise (e.g. the W example's best fit is the geometric one).
  std::optional<Expectation> non_geometric;
  // The plane fits' and the 3D circle fits' expectations on the case embedded in a tilted plane,
  // when they differ from the 2D ones (collinear-like cases: the plane is not unique either).
  std::optional<Expectation> plane3;
  std::optional<Expectation> circle3;
};

struct AdversarialCase3 {
  std::string name;
  std::string description;
  Eigen::Matrix3Xd points;
  Circle3 truth;                             // NaN when the case has no true circle
  Plane3 plane_truth;                        // NaN when the case has no true plane
  Expectation circle;                        // the 3D circle methods'
  std::optional<Expectation> non_geometric;  // as AdversarialCase2::non_geometric
  Expectation plane;                         // the plane methods'
  bool embedded = false;  // an embedded 2D case (projected:<m> then follows m's 2D overrides)
};

// A joint-axis case: marker trajectories and the axis they imply (lab frame of frame 0). The
// expectations are per kind of method: point-based (gl, bcls, geometric-axis, arc:...),
// pose-based single-axis (sara, att, mfha) and two-axis. `correct` means the direction within
// normal_tolerance (rad) and the point within center_tolerance of the truth's point nearest
// `reference`; two-axis is judged on its first axis.
struct AdversarialAxisCase {
  std::string name;
  std::string description;
  MarkerTrajectories distal;
  std::optional<MarkerTrajectories> proximal;
  Axis3 truth;  // NaN when the case has no true axis
  Eigen::Vector3d reference{kNaN, kNaN, kNaN};
  Expectation point_based;
  Expectation pose_based;
  Expectation two_axis;
};

struct CorpusOptions {
  // Points of the large case (a noisy full circle). 10⁶ by default; lower it for slow builds
  // (sanitizers) or quick runs.
  int large_points = 1'000'000;
  // When not empty, only the case of this name (e.g. "large_n", to run it alone at full size).
  std::string only;
};

// The 2D corpus, in a fixed order, with a fixed seed for its noisy cases.
std::vector<AdversarialCase2> circle2_corpus(const CorpusOptions& options = {});
// Every 2D case embedded in a tilted plane (same names), then the 3D-only cases.
std::vector<AdversarialCase3> circle3_corpus(const CorpusOptions& options = {});

// The joint-axis cases, in a fixed order (exact data, no seed needed).
std::vector<AdversarialAxisCase> axis_corpus(const CorpusOptions& options = {});

// The documented exceptions (method × case) to the case defaults.
std::vector<ExpectationOverride> expectation_overrides();

// The expectation for a method on a case: the override if one exists, else the case's
// non_geometric expectation for methods that are not geometric minimisers (constrained and the
// projected algebraic fits in 3D), else the case's default.
Expectation expectation_for(const AdversarialCase2& c, const Circle2Method& method);
Expectation expectation_for(const AdversarialCase3& c, const Circle3Method& method);
Expectation expectation_for(const AdversarialCase3& c, const PlaneMethod& method);
Expectation expectation_for(const AdversarialAxisCase& c, const AxisMethod& method);

// What a fit did on a case, measured against the truth, and whether that meets the expectation.
struct Verdict {
  bool pass = false;
  std::string reason;    // empty when it passes
  bool finite = true;    // output (when written) finite
  bool checked = false;  // the case has a truth and tolerances, so `correct` was measured
  bool correct = false;  // ok and within the case's correctness tolerances (whatever expected)
  double center_error = kNaN;
  double radius_error = kNaN;  // R̂ − R
  double normal_error = kNaN;  // rad, 3D
  double rms_distance = kNaN;  // of the points to the fitted circle/plane
};

Verdict judge(const AdversarialCase2& c, const Expectation& e, const Circle2Fit& fit);
Verdict judge(const AdversarialCase3& c, const Expectation& e, const Circle3Fit& fit);
Verdict judge(const AdversarialCase3& c, const Expectation& e, const PlaneFit& fit);
// center_error: the point's error; normal_error: the direction's (rad); rms_distance: two-axis's
// rms marker residual.
Verdict judge(const AdversarialAxisCase& c, const Expectation& e, const AxisFit& fit);

// One method on one case: what it returned, how long it took, and the verdict.
struct AdversarialRow {
  std::string family;  // "circle2", "plane", "circle3" or "axis"
  std::string method;  // registry name; 3D circle methods run on the svd plane
  std::string case_name;
  Eigen::Index points = 0;
  Expectation expectation;
  FitSummary summary;
  Verdict verdict;
  double wall_time_s = 0;  // of the one fit (no repetitions)
};

// Every 2D method of `methods` on circle2_corpus, then every plane method and every 3D circle
// method (methods.circle3(), on the svd plane) on circle3_corpus, then every joint-axis method
// (make_axis_methods(methods.plane, those 3D circle methods)) on axis_corpus. Serial, so the
// wall times are those of a lone fit.
std::vector<AdversarialRow> run_adversarial(const MethodSet& methods,
                                            const CorpusOptions& options = {});

}  // namespace arcid::exp
