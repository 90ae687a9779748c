// The SVD-form fits (hyper, pratt, taubin) stream the design matrix through a blocked QR and
// take the SVD of its 4×4 R factor; riemann recomputes its sphere points instead of storing
// them. Here each is checked against the plain route on the full n-row matrix (JacobiSVD and
// BDCSVD of Z, the stored sphere points): on random noisy arcs the circles agree to 1e-12 of R.
// Hyper, Pratt, Taubin and Kåsa first try the one-pass moment route; whichever route ran, the
// circle must agree with the full-matrix reference, and the tests below say which route runs
// where (the summary message names it).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

#include "arcid/core/normalize.hpp"
#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/kasa.hpp"
#include "arcid/fitters/circle2/pratt.hpp"
#include "arcid/fitters/circle2/riemann.hpp"
#include "arcid/fitters/circle2/taubin.hpp"
#include "arcs.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// Both routes are backward stable and differ only in rounding (column-pivoted vs. streamed
// Householder QR, then different 4×4 SVDs); the arcs below (span ≥ 45°, σ ≤ 0.1 R) amplify
// rounding by at most ~10³, so 1e-12 of R leaves a margin of ~10 over the observed differences.
constexpr double kAgree = 1e-12;

Circle2 from_algebraic(const Eigen::Vector4d& a) {
  const Eigen::Vector2d center(-a[1] / (2.0 * a[0]), -a[2] / (2.0 * a[0]));
  return {center, std::sqrt(center.squaredNorm() - a[3] / a[0])};
}

// Z = [z u v 1] of the normalized points, stored in full.
Eigen::MatrixX4d design(const Eigen::Matrix2Xd& p, const Normalization2& norm) {
  const Eigen::Matrix2Xd q = norm.apply(p);
  Eigen::MatrixX4d Z(q.cols(), 4);
  Z.col(0) = q.colwise().squaredNorm().transpose();
  Z.col(1) = q.row(0).transpose();
  Z.col(2) = q.row(1).transpose();
  Z.col(3).setOnes();
  return Z;
}

enum class Constraint { hyper, pratt };

// Chernov's HyperSVD/PrattSVD on the full matrix with the SVD solver `Svd`.
template <template <typename> class Svd>
Circle2 reference_constrained(const Eigen::Matrix2Xd& p, Constraint constraint) {
  const Normalization2 norm = compute_normalization<2>(p);
  const Eigen::MatrixX4d Z = design(p, norm);
  Eigen::Matrix4d N;
  if (constraint == Constraint::hyper) {
    N << 8.0 * Z.col(0).mean(), 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0;
  } else {
    N << 0, 0, 0, -2, 0, 1, 0, 0, 0, 0, 1, 0, -2, 0, 0, 0;
  }
  const Svd<Eigen::MatrixXd> svd(Z, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::MatrixXd V = svd.matrixV();
  Eigen::Vector4d a;
  if (s.size() < 4 || s[3] < 1e-12 * s[0]) {  // n = 3: three singular values
    a = V.col(3);
  } else {
    const Eigen::MatrixXd Y = V * s.asDiagonal() * V.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Y * N.inverse() * Y);
    a = V * s.cwiseInverse().asDiagonal() * V.transpose() * eig.eigenvectors().col(1);
  }
  return denormalize(from_algebraic(a), norm);
}

// TaubinSVD: the last right singular vector of [(z − M_z)/(2√M_z), u, v].
template <template <typename> class Svd>
Circle2 reference_taubin(const Eigen::Matrix2Xd& p) {
  const Normalization2 norm = compute_normalization<2>(p);
  Eigen::MatrixXd Z = design(p, norm).leftCols<3>();
  const double Mz = Z.col(0).mean();
  const double root = 2.0 * std::sqrt(Mz);
  Z.col(0) = (Z.col(0).array() - Mz) / root;
  const Svd<Eigen::MatrixXd> svd(Z, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::Vector3d w = svd.matrixV().col(2);
  const double A = w[0] / root;
  return denormalize(from_algebraic(Eigen::Vector4d(A, w[1], w[2], -Mz * A)), norm);
}

// Lillekjendlie's plane through the stored sphere points (⟨z⟩ = ¼; SWFL weights (1 + z)² when
// `weighted`): the weighted centroid, then the eigenvectors of the weighted scatter about it.
Circle2 reference_riemann(const Eigen::Matrix2Xd& p, bool weighted = false) {
  const Normalization2 norm = compute_normalization<2>(p);
  const double k = 0.5;
  const Eigen::Matrix2Xd q = norm.apply(p) * k;
  Eigen::Matrix3Xd sphere(3, q.cols());
  Eigen::VectorXd w(q.cols());
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    const double z = q.col(i).squaredNorm();
    sphere.col(i) = Eigen::Vector3d(q(0, i), q(1, i), z) / (1.0 + z);
    w[i] = weighted ? (1.0 + z) * (1.0 + z) : 1.0;
  }
  const Eigen::Vector3d mean = sphere * w / w.sum();
  const Eigen::Matrix3Xd centred = sphere.colwise() - mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred * w.asDiagonal() *
                                                           centred.transpose());
  const Eigen::Vector3d normal = eig.eigenvectors().col(0);
  const double c = -normal.dot(mean);
  const Circle2 scaled = from_algebraic(Eigen::Vector4d(normal[2] + c, normal[0], normal[1], c));
  return denormalize({scaled.center / k, scaled.radius / k}, norm);
}

// Karimäki's uncorrected closed form (CIRCLF) from the stored normalized points, moments about
// the point n/3 as the fit takes them: the circle minimising χ̃² of ε = ½ρr² − (1 + ρd)(x sin φ −
// y cos φ) + ½ρd² + d.
Circle2 reference_karimaki(const Eigen::Matrix2Xd& p) {
  const Normalization2 norm = compute_normalization<2>(p);
  const Eigen::Matrix2Xd q = norm.apply(p);
  const Eigen::Index n = q.cols();
  const Eigen::Vector2d o = q.col(n / 3);
  const Eigen::Matrix2Xd d = q.colwise() - o;
  const Eigen::RowVectorXd r = d.colwise().squaredNorm();
  const double mx = d.row(0).mean(), my = d.row(1).mean(), mr = r.mean();
  const auto cov = [&](const Eigen::RowVectorXd& a, double ma, const Eigen::RowVectorXd& b,
                       double mb) { return a.dot(b) / static_cast<double>(n) - ma * mb; };
  const Eigen::RowVectorXd x = d.row(0), y = d.row(1);
  const double Cxx = cov(x, mx, x, mx), Cxy = cov(x, mx, y, my), Cyy = cov(y, my, y, my);
  const double Cxr = cov(x, mx, r, mr), Cyr = cov(y, my, r, mr), Crr = cov(r, mr, r, mr);
  const double phi =
      0.5 * std::atan2(2.0 * (Cxy * Crr - Cxr * Cyr), Crr * (Cxx - Cyy) - Cxr * Cxr + Cyr * Cyr);
  const double s = std::sin(phi), c = std::cos(phi);
  const double kappa = (s * Cxr - c * Cyr) / Crr;
  const double delta = -kappa * mr + s * mx - c * my;
  const double root = std::sqrt(1.0 - 4.0 * delta * kappa);
  const double rho = 2.0 * kappa / root, dist = 2.0 * delta / (1.0 + root);
  const Circle2 normalized{o + (dist + 1.0 / rho) * Eigen::Vector2d(s, -c), 1.0 / std::abs(rho)};
  return denormalize(normalized, norm);
}

::testing::AssertionResult agrees(const Circle2Fit& fit, const Circle2& reference, double radius) {
  if (!fit.summary.ok()) return ::testing::AssertionFailure() << "fit failed";
  const double dc = (fit.circle.center - reference.center).norm() / radius;
  const double dr = std::abs(fit.circle.radius - reference.radius) / radius;
  if (dc <= kAgree && dr <= kAgree) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "centre differs by " << dc << " R, radius by " << dr
                                       << " R (tolerance " << kAgree << ")";
}

template <typename Matrix>
using Jacobi = Eigen::JacobiSVD<Matrix>;
template <typename Matrix>
using Bdc = Eigen::BDCSVD<Matrix>;

// A random noisy arc: R in 1e-2..1e3, centre within 10³ R of the origin, span from
// `min_span_deg` to 360°, σ/R = 10^(log_sigma_low + log_sigma_range·U), n points in order.
struct RandomArc {
  Eigen::Matrix2Xd points;
  double radius;
  std::string what;  // for the trace
};
RandomArc random_arc(boost::random::mt19937_64& engine, int n, double min_span_deg,
                     double log_sigma_low, double log_sigma_range, std::uint64_t noise_seed) {
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  const double radius = std::pow(10.0, -2.0 + 5.0 * unit(engine));
  const Circle2 truth{{(unit(engine) - 0.5) * 2e3 * radius, (unit(engine) - 0.5) * 2e3 * radius},
                      radius};
  const double span = (min_span_deg + (360.0 - min_span_deg) * unit(engine)) * pi / 180.0;
  const double sigma = radius * std::pow(10.0, log_sigma_low + log_sigma_range * unit(engine));
  RandomArc arc{
      test::add_noise(test::arc_points(truth, 2.0 * pi * unit(engine), span, n), sigma, noise_seed),
      radius, ""};
  arc.what = "n " + std::to_string(n) + ", span " + std::to_string(span * 180.0 / pi) + "°, σ/R " +
             std::to_string(sigma / radius);
  return arc;
}

TEST(Circle2SvdReference, StreamedRFactorAgreesWithFullMatrixSvd) {
  const std::uint64_t seed = test::seed_for("Circle2SvdReference.StreamedRFactor");
  boost::random::mt19937_64 engine(seed);
  // Sizes around the 64-row block boundary and several blocks.
  const int sizes[] = {3, 4, 7, 20, 63, 64, 65, 129, 1000, 4000};
  for (int trial = 0; trial < 60; ++trial) {
    const RandomArc arc = random_arc(engine, sizes[trial % std::size(sizes)], 45.0, -4.0, 3.0,
                                     seed + static_cast<std::uint64_t>(trial));
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial) + ", " +
                 arc.what);
    const Eigen::Matrix2Xd& points = arc.points;
    const double radius = arc.radius;
    EXPECT_TRUE(agrees(fit_circle_hyper(points),
                       reference_constrained<Jacobi>(points, Constraint::hyper), radius));
    EXPECT_TRUE(agrees(fit_circle_hyper(points),
                       reference_constrained<Bdc>(points, Constraint::hyper), radius));
    EXPECT_TRUE(agrees(fit_circle_pratt(points),
                       reference_constrained<Jacobi>(points, Constraint::pratt), radius));
    EXPECT_TRUE(agrees(fit_circle_pratt(points),
                       reference_constrained<Bdc>(points, Constraint::pratt), radius));
    EXPECT_TRUE(agrees(fit_circle_taubin(points), reference_taubin<Jacobi>(points), radius));
    EXPECT_TRUE(agrees(fit_circle_taubin(points), reference_taubin<Bdc>(points), radius));
    EXPECT_TRUE(agrees(fit_circle_riemann(points), reference_riemann(points), radius));
  }
}

// The summary messages of the two routes.
constexpr std::string_view kMomentRoute = "closed form (one-pass moments)";
constexpr std::string_view kRiemannOnePass = "closed form (sphere plane, one pass)";
bool took_svd_route(const Circle2Fit& fit) {
  return fit.summary.message == "closed form (SVD)" || fit.summary.message == "exact fit (SVD)";
}

// Kåsa's centre and radius from the full n×3 least-squares problem [2u 2v 1]·(a, b, k) = z.
Circle2 reference_kasa(const Eigen::Matrix2Xd& p) {
  const Normalization2 norm = compute_normalization<2>(p);
  const Eigen::Matrix2Xd q = norm.apply(p);
  Eigen::MatrixX3d A(q.cols(), 3);
  A.col(0) = 2.0 * q.row(0).transpose();
  A.col(1) = 2.0 * q.row(1).transpose();
  A.col(2).setOnes();
  const Eigen::VectorXd z = q.colwise().squaredNorm().transpose();
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(z);
  return denormalize({x.head<2>(), std::sqrt(x[2] + x.head<2>().squaredNorm())}, norm);
}

// Well-posed arcs (span ≥ 60°, σ ≤ 0.1 R, offsets up to 10³ R, points in order): the moment
// route runs for every method and agrees with the full-matrix SVD to 1e-12 R; Riemann (plain and
// weighted) takes its one-pass scatter and agrees with the stored sphere points' eigenvectors;
// Karimäki takes its one-pass moments and agrees with CIRCLF's formulas on the stored points.
TEST(Circle2SvdReference, MomentRouteRunsOnWellPosedArcsAndAgreesWithSvd) {
  const std::uint64_t seed = test::seed_for("Circle2SvdReference.MomentRoute");
  boost::random::mt19937_64 engine(seed);
  const int sizes[] = {8, 20, 66, 100, 1000, 10000};
  int moment_route = 0, fits = 0, riemann_one_pass = 0, karimaki_one_pass = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const RandomArc arc = random_arc(engine, sizes[trial % std::size(sizes)], 60.0, -3.0, 2.0,
                                     seed + static_cast<std::uint64_t>(trial));
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial) + ", " +
                 arc.what);
    const Eigen::Matrix2Xd& points = arc.points;
    const double radius = arc.radius;
    const Circle2Fit fits_by_method[] = {fit_circle_hyper(points), fit_circle_pratt(points),
                                         fit_circle_taubin(points), fit_circle_kasa(points)};
    const Circle2 references[] = {reference_constrained<Jacobi>(points, Constraint::hyper),
                                  reference_constrained<Jacobi>(points, Constraint::pratt),
                                  reference_taubin<Jacobi>(points), reference_kasa(points)};
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(agrees(fits_by_method[k], references[k], radius)) << "method " << k;
      moment_route += fits_by_method[k].summary.message == kMomentRoute;
      ++fits;
    }
    const Circle2Fit karimaki = fit_circle_karimaki(points, {.correction = false});
    EXPECT_TRUE(agrees(karimaki, reference_karimaki(points), radius));
    karimaki_one_pass += karimaki.summary.message == "closed form (uncorrected, one pass)";
    karimaki_one_pass += fit_circle_karimaki(points).summary.message ==
                         "closed form + first-order correction (one pass)";
    for (const bool weighted : {false, true}) {
      const Circle2Fit riemann = fit_circle_riemann(points, {.weighted = weighted});
      EXPECT_TRUE(agrees(riemann, reference_riemann(points, weighted), radius));
      riemann_one_pass += riemann.summary.message == kRiemannOnePass;
    }
  }
  EXPECT_EQ(moment_route, fits);
  EXPECT_EQ(riemann_one_pass, 120);
  EXPECT_EQ(karimaki_one_pass, 120);
}

// Hard cases leave the moment route: short flat arcs, near-exact data on a short arc, and a
// point order that puts the shift origin far from a tight cluster (big cancellation). The SVD
// route runs for Hyper, Pratt and Taubin and still agrees with the reference; Kåsa falls back to
// its two-pass moments (its message is then the plain "closed form").
TEST(Circle2SvdReference, HardCasesTakeTheAccurateRoute) {
  const std::uint64_t seed = test::seed_for("Circle2SvdReference.HardCases");
  const Circle2 truth{{3.0, -2.0}, 1.0};
  struct Case {
    const char* what;
    Eigen::Matrix2Xd points;
  };
  Eigen::Matrix2Xd far_origin =
      test::add_noise(test::arc_points(truth, 0.0, 1e-3, 201), 1e-9, seed);
  far_origin.col(100) = Eigen::Vector2d(3.0 - 1.0, -2.0);  // the middle point, opposite the arc
  const Case cases[] = {
      {"2° arc, σ = 1e-4 R",
       test::add_noise(test::arc_points(truth, 0.3, 2.0 * pi / 180.0, 50), 1e-4, seed + 1)},
      {"10° arc, exact", test::arc_points(truth, 1.0, 10.0 * pi / 180.0, 30)},
      {"origin far from a 0.06° cluster", far_origin},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const Circle2Fit hyper = fit_circle_hyper(c.points), pratt = fit_circle_pratt(c.points),
                     taubin = fit_circle_taubin(c.points), kasa = fit_circle_kasa(c.points);
    EXPECT_TRUE(took_svd_route(hyper)) << hyper.summary.message;
    EXPECT_TRUE(took_svd_route(pratt)) << pratt.summary.message;
    EXPECT_TRUE(took_svd_route(taubin)) << taubin.summary.message;
    EXPECT_EQ(kasa.summary.message, "closed form");
    EXPECT_TRUE(agrees(hyper, reference_constrained<Jacobi>(c.points, Constraint::hyper), 1.0));
    EXPECT_TRUE(agrees(pratt, reference_constrained<Jacobi>(c.points, Constraint::pratt), 1.0));
    EXPECT_TRUE(agrees(taubin, reference_taubin<Jacobi>(c.points), 1.0));
  }
  // Riemann's one-pass scatter is about the middle point's sphere image: with that point far
  // from the cluster it runs the two-pass scatter, and agrees with the stored-point reference.
  const Circle2Fit riemann = fit_circle_riemann(far_origin);
  EXPECT_EQ(riemann.summary.message, "closed form (sphere plane)");
  EXPECT_TRUE(agrees(riemann, reference_riemann(far_origin), 1.0));
}

// Inputs the one-pass route cannot judge reach the full prologue, which reports them exactly.
TEST(Circle2SvdReference, MomentRouteLeavesBadInputToThePrologue) {
  Eigen::Matrix2Xd points = test::arc_points({{0.0, 0.0}, 1.0}, 0.0, 2.0, 10);
  points(1, 4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fit_circle_hyper(points).summary.status, FitStatus::non_finite_input);
  EXPECT_EQ(fit_circle_kasa(points).summary.status, FitStatus::non_finite_input);
  const Eigen::Matrix2Xd same = Eigen::Matrix2Xd::Constant(2, 5, 7.0);
  EXPECT_EQ(fit_circle_pratt(same).summary.status, FitStatus::degenerate_input);
  const Eigen::Matrix2Xd two = test::arc_points({{0.0, 0.0}, 1.0}, 0.0, 2.0, 2);
  EXPECT_EQ(fit_circle_taubin(two).summary.status, FitStatus::too_few_points);
  Eigen::Matrix2Xd line(2, 4);
  line << 0, 1, 2, 3, 0, 1, 2, 3;
  EXPECT_EQ(fit_circle_hyper(line).summary.status, FitStatus::degenerate_input);
  EXPECT_EQ(fit_circle_kasa(line).summary.status, FitStatus::degenerate_input);
}

}  // namespace
}  // namespace arcid
