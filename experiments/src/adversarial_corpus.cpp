#include "arcid/experiments/adversarial_corpus.hpp"
#include "arcid/core/units.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "arcid/core/lines.hpp"
#include "arcid/experiments/kcr.hpp"
#include "arcid/generators/engine.hpp"
#include "arcid/generators/hinge_markers.hpp"

namespace arcid::exp {
namespace {

constexpr double pi = std::numbers::pi;

// Correctness on exact data, relative to R: the points carry rounding of their own magnitude
// (ε ≈ 2e-16) and a 90° arc amplifies it by at most ~10²; 1e-9 leaves three orders of margin.
constexpr double kExactRelative = 1e-9;
// The normal of a plane through exact points spanning ≥ 1° is fixed to ~ε/θ ≈ 1e-14 rad.
constexpr double kExactNormal = 1e-9;
// Noisy cases: a fixed seed, so each is one deterministic draw; 8 standard deviations of the KCR
// bound leave room for the geometric fit's heavy tails on short arcs (docs/methods.md §3).
constexpr double kKcrMultiple = 8.0;

Eigen::Matrix2Xd arc(const Circle2& c, double start, double span, int n, bool closed = false) {
  Eigen::Matrix2Xd p(2, n);
  const double step = closed ? span / n : span / std::max(1, n - 1);
  for (int i = 0; i < n; ++i) {
    const double t = start + step * i;
    p.col(i) = c.center + c.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
  }
  return p;
}

Eigen::Matrix2Xd add_noise(Eigen::Matrix2Xd p, double sigma, std::uint64_t stream) {
  gen::Engine engine = gen::trial_engine(20260913, stream, 0);
  boost::random::normal_distribution<double> normal(0.0, sigma);
  for (Eigen::Index i = 0; i < p.size(); ++i) p.data()[i] += normal(engine);
  return p;
}

Expectation status(Expected e, std::string_view why) { return {.outcome = e, .why = why}; }

Expectation exact(double radius, std::string_view why) {
  return {.outcome = Expected::correct,
          .center_tolerance = kExactRelative * radius,
          .radius_tolerance = kExactRelative * radius,
          .normal_tolerance = kExactNormal,
          .why = why};
}

// Tolerances from the KCR bound at the true points (kKcrMultiple standard deviations).
Expectation from_kcr(const Circle2& truth, const Eigen::Matrix2Xd& true_points, double sigma,
                     std::string_view why) {
  const Eigen::Matrix3d K = kcr_circle2(truth, true_points, sigma);
  return {.outcome = Expected::correct,
          .center_tolerance = kKcrMultiple * std::sqrt(K(0, 0) + K(1, 1)),
          .radius_tolerance = kKcrMultiple * std::sqrt(K(2, 2)),
          // the out-of-plane noise of a circle in space tilts the normal by ~σ/(R√n)
          .normal_tolerance = kKcrMultiple * sigma / (truth.radius * std::sqrt(true_points.cols())),
          .why = why};
}

AdversarialCase2 make(std::string name, std::string description, Eigen::Matrix2Xd points,
                      Circle2 truth, double scale, Expectation expect) {
  AdversarialCase2 c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.points = std::move(points);
  c.truth = truth;
  c.scale = scale;
  c.expect = expect;
  return c;
}

const Circle2 kUnit{{0.0, 0.0}, 1.0};

// The tilted plane of the 3D embedding: (x, y) ↦ Q·(x, y, 0) + t, with Q a rotation about a
// generic axis (no coordinate plane) and t of the case's scale.
struct Embedding {
  Eigen::Matrix3d Q;
  Eigen::Vector3d t;
  Eigen::Vector3d operator()(const Eigen::Vector2d& p) const {
    return Q * Eigen::Vector3d(p.x(), p.y(), 0.0) + t;
  }
};

Embedding embedding(double scale) {
  return {Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
          scale * Eigen::Vector3d(0.4, -0.7, 1.1)};
}

Expectation with_normal(Expectation e, double normal_tolerance) {
  e.normal_tolerance = normal_tolerance;
  return e;
}

bool is_status(Expected e) {
  return e == Expected::too_few_points || e == Expected::non_finite_input ||
         e == Expected::degenerate_input;
}

bool all_finite(const Circle2& c) { return c.center.allFinite() && std::isfinite(c.radius); }
bool all_finite(const Circle3& c) {
  return c.center.allFinite() && c.normal.allFinite() && std::isfinite(c.radius);
}

// Shared part of the three judges: the status classes, given what was measured.
void decide(const Expectation& e, const FitSummary& s, Verdict& v, double cost, double truth_cost) {
  const bool failed = !s.output_written;
  const bool failure_status = failed && s.status != FitStatus::ok;
  if (s.output_written && !v.finite) {
    v.reason = "non-finite output with status " + std::string(to_string(s.status));
    return;
  }
  if (s.status == FitStatus::ok && !s.output_written) {
    v.reason = "status ok without an output";
    return;
  }
  const auto need_status = [&](FitStatus want) {
    if (s.status != want) {
      v.reason =
          "expected " + std::string(to_string(want)) + ", got " + std::string(to_string(s.status));
    }
  };
  switch (e.outcome) {
    case Expected::too_few_points:
      need_status(FitStatus::too_few_points);
      break;
    case Expected::non_finite_input:
      need_status(FitStatus::non_finite_input);
      break;
    case Expected::degenerate_input:
      need_status(FitStatus::degenerate_input);
      break;
    case Expected::correct:
      if (!v.correct) {
        v.reason = s.ok() ? "ok but outside tolerance"
                          : "expected a correct fit, got " + std::string(to_string(s.status));
      }
      break;
    case Expected::correct_or_fail:
      if (!v.correct && !failure_status) {
        v.reason = std::string(to_string(s.status)) + " with a wrong output";
      }
      break;
    case Expected::fits_or_fail:
      if (!failure_status && !(s.ok() && v.rms_distance <= e.fit_tolerance)) {
        v.reason = std::string(to_string(s.status)) + " that does not fit the points";
      }
      break;
    case Expected::no_worse_than_truth:
      // 1e-12 relative: the costs are sums of the same O(n) squares, equal to rounding at a tie.
      if (!(s.ok() && cost <= truth_cost * (1.0 + 1e-12))) {
        v.reason = s.ok() ? "ok but fits worse than the true circle"
                          : "expected ok, got " + std::string(to_string(s.status));
      }
      break;
    case Expected::finite:
      break;
  }
  v.pass = v.reason.empty();
}

template <typename Case>
std::vector<Case> only(std::vector<Case> cases, const std::string& name) {
  if (name.empty()) return cases;
  std::erase_if(cases, [&](const Case& c) { return c.name != name; });
  return cases;
}

}  // namespace

std::string_view to_string(Expected expected) {
  switch (expected) {
    case Expected::too_few_points:
      return "too_few_points";
    case Expected::non_finite_input:
      return "non_finite_input";
    case Expected::degenerate_input:
      return "degenerate_input";
    case Expected::correct:
      return "correct";
    case Expected::correct_or_fail:
      return "correct_or_fail";
    case Expected::fits_or_fail:
      return "fits_or_fail";
    case Expected::no_worse_than_truth:
      return "no_worse_than_truth";
    case Expected::finite:
      return "finite";
  }
  return "unknown";
}

std::vector<AdversarialCase2> circle2_corpus(const CorpusOptions& options) {
  std::vector<AdversarialCase2> cases;
  const Circle2 none{};
  const auto too_few = status(Expected::too_few_points, "every method needs 3 points");
  cases.push_back(make("empty", "no points", Eigen::Matrix2Xd(2, 0), none, 1, too_few));
  cases.push_back(make("one_point", "one point", arc(kUnit, 0, 0, 1), none, 1, too_few));
  cases.push_back(make("two_points", "two points", arc(kUnit, 0, pi / 2, 2), none, 1, too_few));
  cases.push_back(make("three_points", "three exact points: the circle through them",
                       arc(kUnit, 0.1, 4.0, 3), kUnit, 1, exact(1, "three points fix one circle")));

  const Circle2 base{{2.0, -1.0}, 3.0};
  const Eigen::Matrix2Xd base_arc = arc(base, 0.2, pi / 2, 20);
  const auto bad = [&](Eigen::Index row, Eigen::Index col, double value) {
    Eigen::Matrix2Xd p = base_arc;
    p(row, col) = value;
    return p;
  };
  const auto non_finite = status(Expected::non_finite_input, "validated before any algebra");
  const double inf = std::numeric_limits<double>::infinity();
  cases.push_back(
      make("nan_x", "90° arc, x of the first point NaN", bad(0, 0, kNaN), base, 3, non_finite));
  cases.push_back(
      make("nan_y", "90° arc, y of the last point NaN", bad(1, 19, kNaN), base, 3, non_finite));
  cases.push_back(
      make("inf_x", "90° arc, x of a middle point +Inf", bad(0, 10, inf), base, 3, non_finite));
  cases.push_back(
      make("minus_inf_y", "90° arc, y of a point −Inf", bad(1, 7, -inf), base, 3, non_finite));

  const auto coincide = status(Expected::degenerate_input, "no circle through one point");
  cases.push_back(make("all_equal", "10 copies of (3, −4)",
                       Eigen::Matrix2Xd(Eigen::Vector2d(3, -4).replicate(1, 10)), none, 5,
                       coincide));
  {
    // 1e7 + k·ulp: distinct doubles, a spread of rounding only.
    Eigen::Matrix2Xd p(2, 10);
    for (int i = 0; i < 10; ++i) {
      p(0, i) = 1e7 + i * std::numeric_limits<double>::epsilon() * 1e7;
      p(1, i) = -1e7 + (i % 3) * std::numeric_limits<double>::epsilon() * 1e7;
    }
    cases.push_back(make("all_equal_to_ulps",
                         "10 points at (1e7, −1e7) differing by a few ulps (rounding only)", p,
                         none, 1e7, coincide));
  }
  {
    Eigen::Matrix2Xd p(2, 60);
    const Eigen::Matrix2Xd a = arc(base, 0.2, pi / 2, 20);
    for (int i = 0; i < 60; ++i) p.col(i) = a.col(i % 20);
    cases.push_back(make("duplicates", "90° arc of 20 points, each three times", p, base, 3,
                         exact(3, "repeated points weigh the same circle")));
  }
  {
    Eigen::Matrix2Xd p(2, 3);
    p << 1, 1, 4,  //
        2, 2, 6;
    AdversarialCase2 c = make("duplicate_pair", "three points, two of them equal", p, none, 5,
                              {.outcome = Expected::fits_or_fail,
                               .fit_tolerance = 1e-9 * 5,
                               .why = "every circle through the two distinct points fits: "
                                      "degenerate, or one of them"});
    c.plane3 = status(Expected::degenerate_input, "two distinct points: no unique plane");
    c.circle3 = c.plane3;
    cases.push_back(std::move(c));
  }
  const auto collinear = status(Expected::degenerate_input, "no finite circle fits a line");
  {
    Eigen::Matrix2Xd p(2, 20);
    for (int i = 0; i < 20; ++i) p.col(i) << i, 0.5 * i + 1.0;
    AdversarialCase2 c =
        make("collinear", "20 points on y = x/2 + 1 (exact in binary)", p, none, 10, collinear);
    c.plane3 = status(Expected::degenerate_input, "the plane through a line is not unique");
    c.circle3 = c.plane3;
    cases.push_back(std::move(c));
  }
  {
    Eigen::Matrix2Xd p(2, 20);
    const Eigen::Vector2d d(std::cos(0.3), std::sin(0.3));
    for (int i = 0; i < 20; ++i) p.col(i) = Eigen::Vector2d(3, 4) + (-1.0 + i / 9.5) * d;
    AdversarialCase2 c = make("collinear_tilted",
                              "20 points on a tilted line through (3, 4): collinear up to rounding",
                              p, none, 5, collinear);
    c.plane3 = status(Expected::degenerate_input, "the plane through a line is not unique");
    c.circle3 = c.plane3;
    cases.push_back(std::move(c));
  }
  {
    // Sagitta 1e-12 of the chord 2: R = chord²/(8·sagitta) = 2.5e11, on a tilted chord through
    // (3, 4). Built as offsets h(x) = x²/(R + √(R² − x²)) from the tangent line (coordinates
    // from the far centre would round to 2.5e11·ε ≈ 6e-5, far above the sagitta).
    const double R = 2.5e11;
    const Eigen::Vector2d mid(3, 4), d(std::cos(0.3), std::sin(0.3)), normal(-d.y(), d.x());
    const Circle2 truth{mid + R * normal, R};
    Eigen::Matrix2Xd p(2, 20);
    for (int i = 0; i < 20; ++i) {
      const double x = -1.0 + i / 9.5;
      p.col(i) = mid + x * d + (x * x / (R + std::sqrt(R * R - x * x))) * normal;
    }
    AdversarialCase2 c =
        make("nearly_collinear", "20 points on a circle whose sagitta is 1e-12 of the chord", p,
             truth, 1,
             // The curvature carries ~ε/1e-12 ≈ 1e-4 relative error: 1e-3 R.
             {.outcome = Expected::correct_or_fail,
              .center_tolerance = 1e-3 * R,
              .radius_tolerance = 1e-3 * R,
              .why = "the curvature is 1e-12 of the spread, at the coordinates' rounding ~1e-16: "
                     "a line (degenerate) or the circle to a few digits"});
    c.plane3 = status(Expected::degenerate_input,
                      "σ₂/σ₁ ≈ 1e-12 is below the plane fits' collinearity limit 1e-9");
    c.circle3 = c.plane3;
    cases.push_back(std::move(c));
  }
  for (const double R : {1e6, 1e-6}) {
    const Circle2 truth{{0.5 * R, -0.25 * R}, R};
    cases.push_back(make(R > 1 ? "radius_1e6" : "radius_1e-6", "90° arc of 20 points",
                         arc(truth, 0.3, pi / 2, 20), truth, R,
                         exact(R, "normalization makes the fit scale-free")));
  }
  {
    const Circle2 truth{{1e7, -1e7}, 1.0};
    // The coordinates' rounding is 1e7·ε ≈ 2e-9 of R = 1; 1e-7 allows ~50 of those ulps.
    cases.push_back(make("offset_1e7", "90° arc of R = 1 centred at (1e7, −1e7)",
                         arc(truth, 0.3, pi / 2, 20), truth, 1,
                         {.outcome = Expected::correct,
                          .center_tolerance = 1e-7,
                          .radius_tolerance = 1e-7,
                          .normal_tolerance = 1e-7,
                          .why = "centring first: the offset costs only its rounding"}));
  }
  for (const double span_deg : {1.0, 5.0}) {
    const Circle2 truth{{1.0, 2.0}, 10.0};
    // Exact points: the centre's sensitivity to the coordinates' rounding grows like 1/θ² (≈ 3e3
    // at 1°) for the geometric fit, yet the errors stay ~1e-12 R: kExactRelative has 100× margin.
    cases.push_back(make(span_deg < 2 ? "arc_1deg" : "arc_5deg", "exact points, 20 on the arc",
                         arc(truth, 0.7, span_deg * kRadiansPerDegree, 20), truth, 10,
                         exact(10, "exact points determine the circle on any arc")));
  }
  {
    const Circle2 truth{{1.0, 2.0}, 10.0};
    const double sigma = 1e-3;
    const Eigen::Matrix2Xd t = arc(truth, 0.7, 5.0 * kRadiansPerDegree, 2000);
    cases.push_back(make("arc_5deg_noisy", "2000 points on a 5° arc of R = 10, σ = 1e-3",
                         add_noise(t, sigma, 5), truth, 10,
                         from_kcr(truth, t, sigma, "within 8σ of the KCR bound")));
  }
  {
    Eigen::Matrix2Xd p(2, 21);
    p.leftCols(20) = arc(base, 0.0, 2 * pi, 20, true);
    p.col(20) = base.center;
    AdversarialCase2 c =
        make("point_at_centre", "20 points on a full circle plus its centre", p, base, 3,
             {.outcome = Expected::no_worse_than_truth,
              .why = "r_i = 0 has no direction; the fit must still descend below the truth's F"});
    c.non_geometric = status(Expected::finite, "not a geometric minimiser: no cost promised");
    c.plane3 = exact(3, "the points are coplanar");
    cases.push_back(std::move(c));
  }
  {
    const Circle2 truth{{5.0, -3.0}, 2.0};
    const double sigma = 1e-3;
    const int n = std::max(3, options.large_points);
    const Eigen::Matrix2Xd t = arc(truth, 0.0, 2 * pi, n, true);
    cases.push_back(make("large_n", "a full circle of " + std::to_string(n) + " points, σ = 1e-3",
                         add_noise(t, sigma, 6), truth, 2,
                         from_kcr(truth, t, sigma, "within 8σ of the KCR bound")));
  }
  for (const double m : {1e150, 1e-150}) {
    const Circle2 truth{{2.0 * m, -1.0 * m}, m};
    cases.push_back(make(m > 1 ? "magnitude_1e150" : "magnitude_1e-150",
                         "90° arc with every coordinate ~1e±150", arc(truth, 0.3, pi / 2, 20),
                         truth, m, exact(m, "squares ~1e±300 stay normal doubles")));
  }
  for (const double m : {1e300, 1e-300}) {
    // Normalization rescales by the largest difference when the squares leave the double range
    // (core/normalize.hpp), and the 3D projection uses overflow-safe norms.
    const Circle2 truth{{2.0 * m, -1.0 * m}, m};
    cases.push_back(make(m > 1 ? "magnitude_1e300" : "magnitude_1e-300",
                         "90° arc with coordinates ~1e±300: their squares overflow/underflow",
                         arc(truth, 0.3, pi / 2, 20), truth, m,
                         exact(m, "no square of a raw coordinate is ever formed")));
  }
  {
    Eigen::Matrix2Xd p(2, 5);
    p << 0, 1, -1, 10, -10,  //
        2, -1.001, -1.001, 0.001, 0.001;
    // Published to 5 digits (docs/methods.md §2.12): 0.05 in centre and radius.
    AdversarialCase2 c = make("w_example", "Chernov's W example (0,2), (±1,−1.001), (±10,0.001)", p,
                              Circle2{{0.0, -3283.3}, 3283.3}, 10,
                              {.outcome = Expected::correct,
                               .center_tolerance = 0.05,
                               .radius_tolerance = 0.05,
                               .normal_tolerance = 1e-9,
                               .why = "the geometric optimum lies below the points"});
    c.non_geometric =
        status(Expected::finite, "another objective: the algebraic circles lie above the points");
    c.plane3 = exact(10, "the points are coplanar");
    c.plane3->center_tolerance = 1e-9 * 10;
    cases.push_back(std::move(c));
  }
  return only(std::move(cases), options.only);
}

std::vector<AdversarialCase3> circle3_corpus(const CorpusOptions& options) {
  std::vector<AdversarialCase3> cases;
  for (const AdversarialCase2& c2 : circle2_corpus(options)) {
    const Embedding E = embedding(c2.scale);
    AdversarialCase3 c;
    c.name = c2.name;
    c.description = c2.description + ", in a tilted plane";
    c.embedded = true;
    c.points.resize(3, c2.points.cols());
    for (Eigen::Index i = 0; i < c2.points.cols(); ++i) {
      const Eigen::Vector2d p = c2.points.col(i);
      // A non-finite 2D coordinate stays in one 3D coordinate (Q would smear it over three).
      c.points.col(i) = p.allFinite() ? E(p) : Eigen::Vector3d(p.x(), p.y(), 0.0);
    }
    const Eigen::Vector3d normal = E.Q.col(2);
    if (all_finite(c2.truth)) {
      c.truth = {E(c2.truth.center), normal, c2.truth.radius};
    }
    c.plane_truth = canonical_plane(normal, normal.dot(E.t));
    c.circle = c2.circle3.value_or(c2.expect);
    c.non_geometric = c2.non_geometric;
    if (c2.plane3) {
      c.plane = *c2.plane3;
    } else if (is_status(c2.expect.outcome)) {
      c.plane = c2.expect;
    } else {
      c.plane = exact(c2.scale, "the points lie in the tilted plane");
      c.plane.normal_tolerance = std::max(kExactNormal, c2.expect.normal_tolerance);
      c.plane.center_tolerance = std::max(c.plane.center_tolerance, c2.expect.center_tolerance);
    }
    cases.push_back(std::move(c));
  }
  {
    AdversarialCase3 c;
    c.name = "collinear_3d";
    c.description = "20 points on a skew line in space";
    c.points.resize(3, 20);
    const Eigen::Vector3d d = Eigen::Vector3d(1, -2, 0.5).normalized();
    for (int i = 0; i < 20; ++i) c.points.col(i) = Eigen::Vector3d(4, 5, -6) + (i - 10.0) * d;
    c.circle = c.plane = status(Expected::degenerate_input, "no unique plane through a line");
    cases.push_back(std::move(c));
  }
  {
    AdversarialCase3 c;
    c.name = "nan_z";
    c.description = "90° arc in space, z of one point NaN";
    const Embedding E = embedding(3);
    const Eigen::Matrix2Xd a = arc(Circle2{{2, -1}, 3}, 0.2, pi / 2, 20);
    c.points.resize(3, 20);
    for (int i = 0; i < 20; ++i) c.points.col(i) = E(a.col(i));
    c.points(2, 4) = kNaN;
    c.circle = c.plane = status(Expected::non_finite_input, "validated before any algebra");
    cases.push_back(std::move(c));
  }
  {
    // Noise along every axis, including out of the plane: the plane and circle to within the
    // bound (the in-plane KCR, and σ/(R√n) for the normal).
    AdversarialCase3 c;
    c.name = "non_coplanar_noise";
    c.description = "120° arc of 40 points, σ = 0.01 on every coordinate";
    const Circle2 truth2{{2, -1}, 3};
    const double sigma = 0.01;
    const Embedding E = embedding(3);
    const Eigen::Matrix2Xd a = arc(truth2, 0.2, 2 * pi / 3, 40);
    gen::Engine engine = gen::trial_engine(20260913, 7, 0);
    boost::random::normal_distribution<double> normal(0.0, sigma);
    c.points.resize(3, 40);
    for (int i = 0; i < 40; ++i) {
      c.points.col(i) = E(a.col(i));
      for (int k = 0; k < 3; ++k) c.points(k, i) += normal(engine);
    }
    const Eigen::Vector3d n = E.Q.col(2);
    c.truth = {E(truth2.center), n, truth2.radius};
    c.plane_truth = canonical_plane(n, n.dot(E.t));
    const Expectation e = from_kcr(truth2, a, sigma, "within 8σ of the KCR bound");
    c.circle = e;
    c.plane = e;
    // The plane's displacement at the centroid: σ/√n.
    c.plane.center_tolerance = kKcrMultiple * sigma / std::sqrt(40.0);
    cases.push_back(std::move(c));
  }
  {
    AdversarialCase3 c;
    c.name = "scattered_3d";
    c.description = "30 points scattered through a cube: no plane, no circle";
    gen::Engine engine = gen::trial_engine(20260913, 8, 0);
    boost::random::normal_distribution<double> normal(0.0, 1.0);
    c.points.resize(3, 30);
    for (Eigen::Index i = 0; i < c.points.size(); ++i) c.points.data()[i] = normal(engine);
    c.circle = c.plane = status(Expected::finite, "some plane and circle, or a status");
    cases.push_back(std::move(c));
  }
  return only(std::move(cases), options.only);
}

std::vector<AdversarialAxisCase> axis_corpus(const CorpusOptions& options) {
  std::vector<AdversarialAxisCase> cases;
  gen::HingeScene scene = gen::ankle_scene();
  const auto hinge = gen::arc_angles(-20 * kRadiansPerDegree, 40 * kRadiansPerDegree, 20);
  const Eigen::Vector3d reference(150.0, -40.0, 260.0);
  // Exact data: rounding ~1e-13 of coordinates ~300 mm, amplified ≲ 10² by a 60° arc and the
  // pose fits: 1e-9 rad and 1e-9 of 300 mm leave a margin of ~1000.
  const Expectation correct{.outcome = Expected::correct,
                            .center_tolerance = 1e-9 * 300.0,
                            .normal_tolerance = 1e-9,
                            .why = "exact hinge data"};
  const auto add = [&](std::string name, std::string description, MarkerTrajectories distal,
                       std::optional<MarkerTrajectories> proximal, Axis3 truth, Expectation point,
                       Expectation pose, Expectation two) {
    cases.push_back({std::move(name), std::move(description), std::move(distal),
                     std::move(proximal), truth, reference, point, pose, two});
  };
  const auto hinge_only =
      status(Expected::degenerate_input, "one joint moves: the other is unobservable");
  const MarkerTrajectories distal = gen::distal_trajectories(scene, hinge);
  add("axis_exact_hinge", "4 markers, 60° hinge, static proximal", distal, std::nullopt, scene.axis,
      correct, correct, hinge_only);
  {
    gen::HingeScene moving = scene;
    gen::move_proximal(moving);
    add("axis_exact_moving_proximal", "4 markers, 60° hinge, proximal moving 8° and 10 mm",
        gen::distal_trajectories(moving, hinge), gen::proximal_trajectories(moving, 20),
        gen::lab_axis(moving, moving.axis), correct, correct, hinge_only);
    MarkerTrajectories d = gen::distal_trajectories(moving, hinge);
    MarkerTrajectories p = gen::proximal_trajectories(moving, 20);
    for (const int f : {3, 7}) d.positions.col(f * 4 + 1).setConstant(kNaN);
    p.positions.col(10 * 4 + 2).setConstant(kNaN);
    add("axis_missing_markers",
        "as axis_exact_moving_proximal, D1 unseen in 2 frames, P2 in 1 (pose methods drop them)", d,
        p, gen::lab_axis(moving, moving.axis), correct, correct, hinge_only);
    add("axis_mismatched_frames", "proximal trajectory one frame shorter than the distal",
        gen::distal_trajectories(moving, hinge), gen::proximal_trajectories(moving, 19), {},
        status(Expected::degenerate_input, "frames do not correspond"),
        status(Expected::degenerate_input, "frames do not correspond"),
        status(Expected::degenerate_input, "frames do not correspond"));
    MarkerTrajectories line = gen::proximal_trajectories(moving, 20);
    for (int f = 0; f < 20; ++f) {
      line.positions.col(f * 4 + 2) =
          0.5 * (line.positions.col(f * 4) + line.positions.col(f * 4 + 1));
      line.positions.col(f * 4 + 3) =
          0.3 * line.positions.col(f * 4) + 0.7 * line.positions.col(f * 4 + 1);
    }
    const auto no_pose = status(Expected::degenerate_input, "collinear proximal markers: no pose");
    add("axis_collinear_proximal", "proximal markers on one line",
        gen::distal_trajectories(moving, hinge), line, {}, no_pose, no_pose, no_pose);
  }
  const auto too_few = status(Expected::too_few_points, "a pose needs 3 markers");
  add("axis_one_marker", "one marker's 60° arc",
      select_markers(distal, std::vector<std::string>{"D0"}), std::nullopt, scene.axis, correct,
      too_few, too_few);
  {
    MarkerTrajectories d = distal;
    for (int f = 0; f < 20; ++f) {
      d.positions.col(f * 4 + 2) = 0.5 * (distal.at(f, 0) + distal.at(f, 1));
      d.positions.col(f * 4 + 3) = 0.25 * distal.at(f, 0) + 0.75 * distal.at(f, 1);
    }
    const auto collinear = status(Expected::degenerate_input, "collinear distal markers: no pose");
    add("axis_collinear_cluster", "4 distal markers on one line (each still on its circle)", d,
        std::nullopt, scene.axis, correct, collinear, collinear);
  }
  {
    MarkerTrajectories d = distal;
    for (int f = 0; f < 20; ++f) d.positions.middleCols(f * 4, 4) = distal.frame(0);
    const auto still = status(Expected::degenerate_input, "no motion, no axis");
    add("axis_no_motion", "20 identical frames", d, std::nullopt, {}, still, still, still);
  }
  {
    MarkerTrajectories d = distal;
    d.positions(1, 17) = kNaN;
    const auto nan = status(Expected::non_finite_input, "one NaN beside finite coordinates");
    add("axis_nan", "y of D1 NaN in frame 4", d, std::nullopt, {}, nan, nan, nan);
  }
  {
    const auto one = status(Expected::too_few_points, "one frame shows no motion");
    MarkerTrajectories d = distal;
    d.positions = distal.frame(0);
    add("axis_one_frame", "a single frame", d, std::nullopt, {}, one, one, one);
  }
  {
    std::vector<Eigen::Vector2d> angles;
    for (int k = 0; k < 40; ++k) {
      const double t = 4 * pi * k / 40;
      angles.emplace_back(25 * kRadiansPerDegree * std::sin(t),
                          15 * kRadiansPerDegree * (std::sin(1.5 * t + 0.4) - std::sin(0.4)));
    }
    const auto any = status(Expected::finite, "a single axis does not describe a 2R motion");
    add("axis_two_axis_exact", "2R chain, 40 frames of combined motion (both joints move)",
        gen::distal_trajectories(scene, angles, true), std::nullopt, scene.axis, any, any, correct);
  }
  return only(std::move(cases), options.only);
}

std::vector<ExpectationOverride> expectation_overrides() {
  const auto finite = [](std::string_view why) { return status(Expected::finite, why); };
  const auto runaway = Expectation{.outcome = Expected::correct_or_fail,
                                   .center_tolerance = 0.05,
                                   .radius_tolerance = 0.05,
                                   .normal_tolerance = 1e-9,
                                   .why =
                                       "plain descent from the algebraic start above the "
                                       "points runs away towards the line: a status"};
  return {
      {"w_example", "lm", runaway},
      {"w_example", "trust-region", runaway},
      {"w_example", "landau", runaway},
      // The variants descend the same objective from the same side (or Kasa's, above it too).
      {"w_example", "lm:kasa-start", runaway},
      {"w_example", "trust-region:dogleg", runaway},
      {"w_example", "landau:accelerated", runaway},
      {"arc_5deg_noisy", "kasa",
       finite("Kåsa's fit is biased towards small circles on short noisy arcs (−10 % here)")},
      {"arc_5deg_noisy", "thomas",
       finite("Thomas–Chan minimise Kåsa's objective: the same bias towards small circles")},
      {"arc_5deg_noisy", "constrained",
       finite("sphere residuals weigh points like Kåsa's objective: biased on short noisy arcs")},
  };
}

namespace {

const ExpectationOverride* find_override(std::string_view case_name, std::string_view method) {
  static const std::vector<ExpectationOverride> overrides = expectation_overrides();
  for (const auto& o : overrides) {
    if (o.case_name == case_name && o.method == method) return &o;
  }
  return nullptr;
}

}  // namespace

Expectation expectation_for(const AdversarialCase2& c, const Circle2Method& method) {
  if (const auto* o = find_override(c.name, method.name)) return o->expectation;
  if (!method.geometric_minimum && c.non_geometric) return *c.non_geometric;
  return c.expect;
}

Expectation expectation_for(const AdversarialCase3& c, const Circle3Method& method) {
  if (c.embedded && method.circle2 != nullptr) {
    if (const auto* o = find_override(c.name, method.circle2->name)) {
      return with_normal(o->expectation, c.circle.normal_tolerance);
    }
  }
  if (const auto* o = find_override(c.name, method.name)) {  // a 3D method's own exception
    return o->expectation;
  }
  if (!method.geometric_minimum && c.non_geometric) return *c.non_geometric;
  return c.circle;
}

Expectation expectation_for(const AdversarialCase3& c, const PlaneMethod& /*method*/) {
  return c.plane;  // no plane method has an exception (the overrides name 2D methods)
}

Expectation expectation_for(const AdversarialAxisCase& c, const AxisMethod& method) {
  if (method.axes == 2) return c.two_axis;
  return method.pose_based ? c.pose_based : c.point_based;
}

Verdict judge(const AdversarialAxisCase& c, const Expectation& e, const AxisFit& fit) {
  Verdict v;
  const FitSummary& s = fit.summary;
  if (s.output_written) {
    v.finite = fit.axis.point.allFinite() && fit.axis.direction.allFinite() &&
               (!fit.second ||
                (fit.second->axis.point.allFinite() && fit.second->axis.direction.allFinite()));
    v.rms_distance = fit.rms_residual;
    if (c.truth.direction.allFinite()) {
      const Eigen::Vector3d d = c.truth.direction.normalized();
      const Eigen::Vector3d nearest = c.truth.point + d * d.dot(c.reference - c.truth.point);
      v.center_error = (fit.axis.point - nearest).norm();
      v.normal_error = angle_between_lines(fit.axis.direction, d);
      v.checked = e.outcome == Expected::correct;
      v.correct =
          s.ok() && v.center_error <= e.center_tolerance && v.normal_error <= e.normal_tolerance;
    }
  }
  decide(e, s, v, kNaN, kNaN);
  return v;
}

Verdict judge(const AdversarialCase2& c, const Expectation& e, const Circle2Fit& fit) {
  Verdict v;
  const FitSummary& s = fit.summary;
  double cost = kNaN, truth_cost = kNaN;
  if (s.output_written) {
    v.finite = all_finite(fit.circle);
    const auto distances = [&](const Circle2& k) {
      // hypot: coordinates ~1e300 would overflow a sum of squares
      Eigen::VectorXd d(c.points.cols());
      for (Eigen::Index i = 0; i < c.points.cols(); ++i) {
        d[i] = std::hypot(c.points(0, i) - k.center.x(), c.points(1, i) - k.center.y()) - k.radius;
      }
      return d;
    };
    cost = distances(fit.circle).squaredNorm();
    v.rms_distance =
        std::sqrt(cost / static_cast<double>(std::max<Eigen::Index>(1, c.points.cols())));
    if (all_finite(c.truth)) {
      truth_cost = distances(c.truth).squaredNorm();
      v.center_error = (fit.circle.center - c.truth.center).stableNorm();
      v.radius_error = fit.circle.radius - c.truth.radius;
      // Correct by the expectation's tolerances, or the case's when the method promises less.
      const Expectation& t =
          e.outcome == Expected::correct || e.outcome == Expected::correct_or_fail ? e : c.expect;
      v.checked = t.radius_tolerance > 0;
      v.correct = s.ok() && v.center_error <= t.center_tolerance &&
                  std::abs(v.radius_error) <= t.radius_tolerance;
    }
  }
  decide(e, s, v, cost, truth_cost);
  return v;
}

Verdict judge(const AdversarialCase3& c, const Expectation& e, const Circle3Fit& fit) {
  Verdict v;
  const FitSummary& s = fit.summary;
  double cost = kNaN, truth_cost = kNaN;
  if (s.output_written) {
    v.finite = all_finite(fit.circle);
    // Σ (distance to the circle)² = Σ h² + (ρ − R)².
    const auto circle_cost = [&](const Circle3& k) {
      const Eigen::Vector3d n = k.normal.normalized();
      double sum = 0;
      for (Eigen::Index i = 0; i < c.points.cols(); ++i) {
        const Eigen::Vector3d w = c.points.col(i) - k.center;
        const double h = n.dot(w);
        const double rho = (w - h * n).stableNorm();
        sum += h * h + (rho - k.radius) * (rho - k.radius);
      }
      return sum;
    };
    cost = circle_cost(fit.circle);
    v.rms_distance =
        std::sqrt(cost / static_cast<double>(std::max<Eigen::Index>(1, c.points.cols())));
    if (all_finite(c.truth)) {
      truth_cost = circle_cost(c.truth);
      v.center_error = (fit.circle.center - c.truth.center).stableNorm();
      v.radius_error = fit.circle.radius - c.truth.radius;
      v.normal_error = angle_between_lines(fit.circle.normal, c.truth.normal);
      const Expectation& t =
          e.outcome == Expected::correct || e.outcome == Expected::correct_or_fail ? e : c.circle;
      v.checked = t.radius_tolerance > 0;
      v.correct = s.ok() && v.center_error <= t.center_tolerance &&
                  std::abs(v.radius_error) <= t.radius_tolerance &&
                  v.normal_error <= t.normal_tolerance;
    }
  }
  decide(e, s, v, cost, truth_cost);
  return v;
}

Verdict judge(const AdversarialCase3& c, const Expectation& e, const PlaneFit& fit) {
  Verdict v;
  const FitSummary& s = fit.summary;
  if (s.output_written) {
    v.finite = fit.plane.normal.allFinite() && std::isfinite(fit.plane.offset);
    const Eigen::Vector3d n = fit.plane.normal;
    v.rms_distance =
        std::sqrt(((n.transpose() * c.points).array() - fit.plane.offset).square().mean());
    if (c.plane_truth.normal.allFinite()) {
      v.normal_error = angle_between_lines(n, c.plane_truth.normal);
      // The planes' separation at the data: the fitted plane's distance from the point of the
      // true plane nearest the centroid (the offsets themselves differ by the normal's tilt
      // times the data's distance from the origin).
      const Eigen::Vector3d m = c.points.rowwise().mean();
      const Eigen::Vector3d on_truth =
          m - (c.plane_truth.normal.dot(m) - c.plane_truth.offset) * c.plane_truth.normal;
      v.center_error = std::abs(n.dot(on_truth) - fit.plane.offset);
      v.correct =
          s.ok() && v.normal_error <= e.normal_tolerance && v.center_error <= e.center_tolerance;
    }
  }
  decide(e, s, v, kNaN, kNaN);
  return v;
}

}  // namespace arcid::exp
