// The streamed plane iterations (lm, tsvd-gn: sums over the points read in place, no n×4
// Jacobian) against a straightforward reference written here: the same start and the same
// iteration on a normalized copy of the points, with the n×4 Jacobian formed explicitly, its
// products taken by Eigen and, for tsvd-gn, the thin SVD of the n×4 scaled Jacobian itself.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "arcid/core/normalize.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"

namespace arcid {
namespace {

// Both paths run the same iteration from the same start; they differ only in how JᵀJ, Jᵀd and
// the SVD's small factors are rounded (summation order, QR by Givens rotations against Eigen's
// SVD of J): ~1e-16·√n relative per iteration. On a well-posed cloud each iteration contracts
// such a perturbation, and both stop at a relative step of 1e-12 (tsvd-gn) or a gradient cosine
// of 1e-13 (lm), so the planes agree to the stopping accuracy: 1e-12 rad on the normal and
// 1e-12 of the spread on the offset (plus the offset's own rounding, ~ε of the centroid's
// distance from the origin). Measured: ~1e-15 relative, with equal iteration counts; a larger gap
// would mean a different iteration.
constexpr double kStreamedAgreement = 1e-12;

struct ReferencePlane {
  Eigen::Vector4d abcd;  // normalized coordinates
  int iterations = 0;
  bool converged = false;  // false: stopped at max_iterations
};

Eigen::VectorXd distances(const Eigen::Matrix3Xd& q, const Eigen::Vector4d& p) {
  return ((p.head<3>().transpose() * q).array() + p[3]).matrix().transpose() / p.head<3>().norm();
}

Eigen::MatrixXd jacobian(const Eigen::Matrix3Xd& q, const Eigen::Vector4d& p) {
  const Eigen::Vector3d a = p.head<3>();
  const double g = a.norm();
  Eigen::MatrixXd J(q.cols(), 4);
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    const double r = a.dot(q.col(i)) + p[3];
    J.row(i).head<3>() = (q.col(i) / g - a * (r / (g * g * g))).transpose();
    J(i, 3) = 1.0 / g;
  }
  return J;
}

// The first point, the one farthest from it, the one farthest from the line through both.
Eigen::Vector4d three_point_start(const Eigen::Matrix3Xd& q) {
  const Eigen::Vector3d p0 = q.col(0);
  const Eigen::Matrix3Xd rel = q.colwise() - p0;
  Eigen::Index far = 0;
  rel.colwise().squaredNorm().maxCoeff(&far);
  const Eigen::Vector3d dir = rel.col(far).normalized();
  Eigen::Index off = 0;
  (rel - dir * (dir.transpose() * rel)).colwise().squaredNorm().maxCoeff(&off);
  const Eigen::Vector3d n = dir.cross(rel.col(off)).normalized();
  Eigen::Vector4d p;
  p << n, -n.dot(p0);
  return p;
}

bool acceptable(double trial, double cost) { return trial <= cost * (1.0 + 1e-13); }

// The distances, F and whether the start already interpolates the points.
struct ReferenceState {
  Eigen::VectorXd d;
  double cost;
  bool converged;
};
ReferenceState start_state(const Eigen::Matrix3Xd& q, const Eigen::Vector4d& p) {
  Eigen::VectorXd d = distances(q, p);
  const double cost = d.squaredNorm();
  return {std::move(d), cost, cost <= 1e-28};
}

// Levenberg–Marquardt on the Newton Hessian, as documented in fitters/src/plane/lm.cpp.
ReferencePlane reference_lm(const Eigen::Matrix3Xd& q, const PlaneLmOptions& options) {
  ReferencePlane out{three_point_start(q)};
  Eigen::Vector4d& p = out.abcd;
  auto [d, cost, converged] = start_state(q, p);
  const double floor = 16.0 * std::numeric_limits<double>::epsilon() *
                       std::sqrt(static_cast<double>(q.cols())) * q.cwiseAbs().maxCoeff();
  double lambda = 1e-3;
  while (!converged && out.iterations < options.max_iterations) {
    ++out.iterations;
    const Eigen::MatrixXd J = jacobian(q, p);
    const Eigen::VectorXd h =
        options.column_scaling ? column_scales(J) : Eigen::VectorXd::Ones(4).eval();
    const Eigen::MatrixXd Js = J * h.asDiagonal();
    if ((Js.transpose() * d).norm() <= Js.norm() * (1e-13 * d.norm() + floor)) {
      converged = true;
      break;
    }
    const Eigen::Vector4d jtd = J.transpose() * d;
    const double g = p.head<3>().norm();
    Eigen::Vector4d v;
    v << p.head<3>() / g, 0.0;
    const Eigen::Vector4d m = g * jtd + cost * v;
    Eigen::Matrix4d hessian = J.transpose() * J;
    const Eigen::Vector4d p_hat = p / p.norm();
    hessian += hessian.norm() * p_hat * p_hat.transpose();
    hessian +=
        (-(m * v.transpose() + v * m.transpose()) + 3.0 * cost * v * v.transpose()) / (g * g);
    hessian.topLeftCorner<3, 3>().diagonal().array() -= cost / (g * g);
    const Eigen::Matrix4d scaled = h.asDiagonal() * hessian * h.asDiagonal();
    bool accepted = false;
    while (!accepted && lambda <= 1e12) {
      Eigen::Matrix4d damped = scaled;
      damped.diagonal().array() += lambda;
      const Eigen::LLT<Eigen::Matrix4d> llt(damped);
      if (llt.info() != Eigen::Success) {
        lambda *= 10.0;
        continue;
      }
      Eigen::Vector4d trial = p + h.asDiagonal() * llt.solve(-(h.asDiagonal() * jtd).eval());
      trial /= trial.norm();
      const Eigen::VectorXd d_trial = distances(q, trial);
      if (acceptable(d_trial.squaredNorm(), cost)) {
        accepted = true;
        p = trial;
        d = d_trial;
        cost = d.squaredNorm();
        converged = cost <= 1e-28;
        lambda = std::max(lambda / 10.0, 1e-12);
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted) {  // λ exhausted: no descent above rounding
      converged = true;
      break;
    }
  }
  out.converged = converged;
  return out;
}

// Gauss–Newton with the truncated-SVD step of eq. 9 on the thin SVD of the n×4 J·diag(h).
ReferencePlane reference_tsvd_gn(const Eigen::Matrix3Xd& q, const PlaneTsvdGnOptions& options) {
  ReferencePlane out{three_point_start(q)};
  Eigen::Vector4d& p = out.abcd;
  auto [d, cost, converged] = start_state(q, p);
  while (!converged && out.iterations < options.max_iterations) {
    ++out.iterations;
    const Eigen::MatrixXd J = jacobian(q, p);
    const Eigen::VectorXd h =
        options.column_scaling ? column_scales(J) : Eigen::VectorXd::Ones(4).eval();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J * h.asDiagonal(),
                                                Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    Eigen::Vector4d scaled_step = Eigen::Vector4d::Zero();
    for (Eigen::Index j = 0; j < 4; ++j) {
      if (s[j] > options.relative_threshold * s[0]) {
        scaled_step -= (svd.matrixU().col(j).dot(d) / s[j]) * svd.matrixV().col(j);
      }
    }
    const Eigen::Vector4d step = h.asDiagonal() * scaled_step;
    double t = 1.0;
    bool descended = false;
    for (int halving = 0; halving <= 20; ++halving, t *= 0.5) {
      const Eigen::VectorXd d_trial = distances(q, p + t * step);
      if (acceptable(d_trial.squaredNorm(), cost)) {
        descended = true;
        p += t * step;
        d = d_trial;
        cost = d.squaredNorm();
        break;
      }
    }
    converged = !descended || t * step.norm() <= 1e-12 * p.norm() || cost <= 1e-28;
  }
  out.converged = converged;
  return out;
}

// The reference's normalized plane mapped back as the fitters do: n·x = n·m − s·D/g.
void expect_same_plane(const PlaneFit& fit, const ReferencePlane& ref, int reference_iterations,
                       const Normalization3& norm) {
  // A slowly converging run may end at its cap (tsvd-gn's rate is λ₁/λ₂ of the scatter, near 1
  // on some arcs): the streamed run must then stop there too, at the same iterate.
  ASSERT_EQ(fit.summary.status, ref.converged ? FitStatus::ok : FitStatus::max_iterations)
      << fit.summary.message;
  const double g = ref.abcd.head<3>().norm();
  const Eigen::Vector3d n = ref.abcd.head<3>() / g;
  const Plane3 expected = canonical_plane(n, n.dot(norm.centroid) - norm.scale * ref.abcd[3] / g);
  const Eigen::Vector3d& fn = fit.plane.normal;
  EXPECT_LE(std::atan2(fn.cross(expected.normal).norm(), fn.dot(expected.normal)),
            kStreamedAgreement);
  EXPECT_NEAR(fit.plane.offset, expected.offset,
              kStreamedAgreement * (norm.scale + norm.centroid.norm()));
  EXPECT_EQ(fit.summary.iterations, reference_iterations);
}

// Noisy arcs in space (span 20°–340°, σ up to 10 % of R, 6 to 2000 points) and noisy planar
// patches: well-posed, some far from the start, with and without column scaling.
TEST(PlaneStreamed, LmAndTsvdGnMatchTheNByFourReference) {
  const std::uint64_t seed = test::seed_for("PlaneStreamedMatchesReference");
  boost::random::mt19937_64 engine(seed);
  boost::random::uniform_real_distribution<double> u(0.0, 1.0);
  const int sizes[] = {6, 20, 100, 2000};
  for (int trial = 0; trial < 40; ++trial) {
    const Circle3 c = test::random_circle3(engine);
    const double span = (20.0 + 320.0 * u(engine)) * std::numbers::pi / 180.0;
    const int n = sizes[trial % 4];
    const Eigen::Matrix3Xd p = test::add_noise(test::arc3_points(c, 2.0 * u(engine), span, n),
                                               0.1 * u(engine) * c.radius, seed + trial);
    const Normalization3 norm = compute_normalization<3>(p);
    const Eigen::Matrix3Xd q = norm.apply(p);
    const bool scaling = trial % 3 != 0;
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    const PlaneLmOptions lm{.column_scaling = scaling};
    const ReferencePlane ref_lm = reference_lm(q, lm);
    expect_same_plane(fit_plane_lm(p, lm), ref_lm, ref_lm.iterations, norm);
    const PlaneTsvdGnOptions tsvd{.column_scaling = scaling};
    const ReferencePlane ref_tsvd = reference_tsvd_gn(q, tsvd);
    expect_same_plane(fit_plane_tsvd_gn(p, tsvd), ref_tsvd, ref_tsvd.iterations, norm);
  }
}

}  // namespace
}  // namespace arcid
