#include "arcid/fitters/axis/two_axis_fit.hpp"

#include <ceres/ceres.h>
#include <ceres/manifold.h>
#include <ceres/sphere_manifold.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>

#include "arcid/fitters/axis/mfha.hpp"
#include "arcid/fitters/axis/sara.hpp"
#include "arcid/fitters/observability.hpp"
#include "axis_data.hpp"
#include "ceres_solver.hpp"

namespace arcid {
namespace {

// [x]×: [x]× y = x × y.
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& x) {
  Eigen::Matrix3d m;
  m << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return m;
}

// ∂/∂a of Rot(a, θ) x (Rodrigues: x cos θ + (a × x) sin θ + a (a·x)(1 − cos θ)) at unit a; the
// sphere manifold keeps only its tangent part.
Eigen::Matrix3d rotation_direction_jacobian(const Eigen::Vector3d& a, double angle,
                                            const Eigen::Vector3d& x) {
  return -std::sin(angle) * cross_matrix(x) +
         (1.0 - std::cos(angle)) * (a.dot(x) * Eigen::Matrix3d::Identity() + a * x.transpose());
}

// ∂/∂(w, v) of R(q) y = y + 2w (v × y) + 2 v × (v × y) for the unit quaternion q = (w, v).
Eigen::Matrix<double, 3, 4> quaternion_jacobian(const Eigen::Vector4d& q,
                                                const Eigen::Vector3d& y) {
  const double w = q[0];
  const Eigen::Vector3d v = q.tail<3>();
  Eigen::Matrix<double, 3, 4> J;
  J.col(0) = 2.0 * v.cross(y);
  J.rightCols<3>() =
      -2.0 * w * cross_matrix(y) +
      2.0 * (v.dot(y) * Eigen::Matrix3d::Identity() + v * y.transpose() - 2.0 * y * v.transpose());
  return J;
}

// All distal markers at one frame, with analytic derivatives: the rotations are built once per
// frame instead of once per marker and derivative. Parameters: θ (2), u1 (2), a1 (3), u2 (2),
// a2 (3), q (4: G's rotation, w first), τ (3); the axis points are p_j = o_j + B_j u_j with o_j,
// B_j fixed at the start.
class FrameResidual final : public ceres::CostFunction {
 public:
  FrameResidual(Eigen::Matrix3Xd reference, Eigen::Matrix3Xd observed, const Eigen::Vector3d& o1,
                const Eigen::Vector3d& o2, const Eigen::Matrix<double, 3, 2>& B1,
                const Eigen::Matrix<double, 3, 2>& B2)
      : y_(std::move(reference)), v_(std::move(observed)), o1_(o1), o2_(o2), B1_(B1), B2_(B2) {
    set_num_residuals(static_cast<int>(3 * y_.cols()));
    *mutable_parameter_block_sizes() = {2, 2, 3, 2, 3, 4, 3};
  }

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    using Vec3 = Eigen::Vector3d;
    const double t1 = x[0][0], t2 = x[0][1];
    const Vec3 a1(x[2]), a2(x[4]), tau(x[6]);
    const Eigen::Vector4d q(x[5][0], x[5][1], x[5][2], x[5][3]);
    const Vec3 p1 = o1_ + B1_ * Eigen::Vector2d(x[1][0], x[1][1]);
    const Vec3 p2 = o2_ + B2_ * Eigen::Vector2d(x[3][0], x[3][1]);
    const Eigen::Matrix3d R1 = Eigen::AngleAxisd(t1, a1).toRotationMatrix();
    const Eigen::Matrix3d R2 = Eigen::AngleAxisd(t2, a2).toRotationMatrix();
    const Eigen::Matrix3d G = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Matrix3d R12 = R1 * R2, I = Eigen::Matrix3d::Identity();
    const auto rows = [&](int i, int block, int size) {
      return Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                 jacobians[i], num_residuals(), size)
          .middleRows(3 * block, 3);
    };
    for (Eigen::Index m = 0; m < y_.cols(); ++m) {
      const Vec3 before_second = G * y_.col(m) + tau - p2;
      const Vec3 turned_second = R2 * before_second;
      const Vec3 before_first = turned_second + p2 - p1;
      const Vec3 turned_first = R1 * before_first;
      Eigen::Map<Vec3>(residuals + 3 * m) = turned_first + p1 - v_.col(m);
      if (jacobians == nullptr) continue;
      const int b = static_cast<int>(m);
      if (jacobians[0] != nullptr) {
        rows(0, b, 2).col(0) = a1.cross(turned_first);
        rows(0, b, 2).col(1) = R1 * a2.cross(turned_second);
      }
      if (jacobians[1] != nullptr) rows(1, b, 2) = (I - R1) * B1_;
      if (jacobians[2] != nullptr)
        rows(2, b, 3) = rotation_direction_jacobian(a1, t1, before_first);
      if (jacobians[3] != nullptr) rows(3, b, 2) = R1 * (I - R2) * B2_;
      if (jacobians[4] != nullptr) {
        rows(4, b, 3) = R1 * rotation_direction_jacobian(a2, t2, before_second);
      }
      if (jacobians[5] != nullptr) rows(5, b, 4) = R12 * quaternion_jacobian(q, y_.col(m));
      if (jacobians[6] != nullptr) rows(6, b, 3) = R12;
    }
    return true;
  }

 private:
  Eigen::Matrix3Xd y_, v_;
  Eigen::Vector3d o1_, o2_;
  Eigen::Matrix<double, 3, 2> B1_, B2_;
};

// Signed angle about unit n from x to y (their components normal to n).
double angle_about(const Eigen::Vector3d& n, const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  const Eigen::Vector3d xp = x - n * n.dot(x), yp = y - n * n.dot(y);
  return std::atan2(n.dot(xp.cross(yp)), xp.dot(yp));
}

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& a, double angle) {
  return Eigen::AngleAxisd(angle, a).toRotationMatrix();
}

struct Geometry {
  Eigen::Vector3d p1, a1, p2, a2;
  Eigen::Vector4d rotation{1.0, 0.0, 0.0, 0.0};  // G's, a unit quaternion (w, x, y, z)
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> theta;
  double cost = kNaN;
  ceres::TerminationType termination = ceres::FAILURE;
  int iterations = 0;
};

// Angles in closed form from the directions (G = I), then the points by linear least squares:
// t_k = (I − R1) p1 + R1 (I − R2) p2.
Geometry start_from(const std::vector<detail::Pose>& poses, const Eigen::Vector3d& a1,
                    const Eigen::Vector3d& a2) {
  Geometry g;
  g.a1 = a1.normalized();
  g.a2 = a2.normalized();
  const auto K = static_cast<Eigen::Index>(poses.size());
  Eigen::MatrixXd A(3 * K, 6);
  Eigen::VectorXd b(3 * K);
  for (Eigen::Index k = 0; k < K; ++k) {
    const Eigen::Matrix3d& R = poses[k].R;
    const double t1 = k == 0 ? 0.0 : angle_about(g.a1, g.a2, R * g.a2);
    const double t2 = k == 0 ? 0.0 : -angle_about(g.a2, g.a1, R.transpose() * g.a1);
    g.theta.emplace_back(t1, t2);
    const Eigen::Matrix3d R1 = rotation_about(g.a1, t1), R2 = rotation_about(g.a2, t2);
    A.block<3, 3>(3 * k, 0) = Eigen::Matrix3d::Identity() - R1;
    A.block<3, 3>(3 * k, 3) = R1 * (Eigen::Matrix3d::Identity() - R2);
    b.segment<3>(3 * k) = poses[k].t;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(1e-10);  // the two slides along the axes are null: the minimum-norm points
  const Eigen::VectorXd p = svd.solve(b);
  g.p1 = p.head<3>();
  g.p2 = p.tail<3>();
  return g;
}

// Ceres LM from g for at most max_iterations.
Geometry refine(const detail::AxisData& data, Geometry g, int max_iterations) {
  const Eigen::Vector3d o1 = g.p1, o2 = g.p2;
  const Eigen::Matrix<double, 3, 2> B1 = plane_basis(g.a1), B2 = plane_basis(g.a2);
  Eigen::Vector2d u1 = Eigen::Vector2d::Zero(), u2 = Eigen::Vector2d::Zero();
  Eigen::Matrix3Xd reference(3, data.markers);
  for (int m = 0; m < data.markers; ++m) reference.col(m) = data.v(0, m);
  ceres::Problem problem;
  for (int k = 0; k < data.kept(); ++k) {
    Eigen::Matrix3Xd observed(3, data.markers);
    for (int m = 0; m < data.markers; ++m) observed.col(m) = data.v(k, m);
    problem.AddResidualBlock(new FrameResidual(reference, std::move(observed), o1, o2, B1, B2),
                             nullptr, g.theta[k].data(), u1.data(), g.a1.data(), u2.data(),
                             g.a2.data(), g.rotation.data(), g.tau.data());
  }
  problem.SetParameterBlockConstant(g.theta[0].data());
  problem.SetManifold(g.a1.data(), new ceres::SphereManifold<3>());
  problem.SetManifold(g.a2.data(), new ceres::SphereManifold<3>());
  problem.SetManifold(g.rotation.data(), new ceres::QuaternionManifold());
  ceres::Solver::Options options =
      detail::least_squares_options(ceres::DENSE_SCHUR, max_iterations);
  // On noisy data the 2R valley is long and flat (the joint directions mix at first order in
  // the angles) and LM creeps along it. A relative cost change of 1e-10 moves the estimate by
  // about sqrt(1e-10 · dof) ≈ 2e-4 of its standard error (dof = 3·markers·frames − parameters,
  // ~400 here), far below the Monte Carlo resolution; on exact data the cost falls by orders of
  // magnitude per step, so this never stops it early (the gradient and step tolerances do).
  options.function_tolerance = 1e-10;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  g.p1 = o1 + B1 * u1;
  g.p2 = o2 + B2 * u2;
  g.a1.normalize();
  g.a2.normalize();
  g.cost = summary.IsSolutionUsable() ? 2.0 * summary.final_cost : kNaN;
  g.termination = summary.termination_type;
  g.iterations = detail::iterations_of(summary);
  return g;
}

// A method's axis direction in the normalized frame (directions are not scaled).
std::optional<Eigen::Vector3d> direction_of(const AxisFit& fit) {
  if (!fit.summary.output_written) return std::nullopt;
  return fit.axis.direction;
}

}  // namespace

AxisFit fit_axis_two_axis(const AxisInput& input, const AxisTwoAxisOptions& options) {
  detail::AxisData data;
  if (const FitSummary s = detail::prepare_axis_data(input, {3, true}, options.validate(), data);
      !s.ok()) {
    return detail::failed_axis(data, s);
  }
  constexpr int kMinFrames = 9;  // 8 independent rows fix vec(a1 a2ᵀ)
  if (data.kept() < kMinFrames) {
    return detail::failed_axis(
        data, fit_failure(FitStatus::too_few_points, "two-axis needs 9 usable frames"));
  }
  std::vector<detail::Pose> poses;
  for (int k = 0; k < data.kept(); ++k) poses.push_back(data.relative(k));
  Eigen::MatrixXd rows(data.kept() - 1, 9);
  for (int k = 1; k < data.kept(); ++k) {
    const Eigen::Matrix3d D = poses[k].R - poses[0].R;
    rows.row(k - 1) = Eigen::Map<const Eigen::Matrix<double, 1, 9>>(D.data());
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> null(rows, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = null.singularValues();
  const double excitation = s[7] / s[0];
  std::vector<AxisDiagnostic> diagnostics{{"excitation", excitation}};
  // 1e-13: rounding of exact rotations gives ~1e-16 when one joint is still; a full ankle
  // circumduction (DP ±35°, IE ±20°) gives only ~1e-9, because over such ranges the chain's
  // trigonometric terms are nearly dependent.
  if (!(excitation > 1e-13)) {
    return detail::failed_axis(
        data, fit_failure(FitStatus::degenerate_input, "the motion does not move both joints"));
  }
  const Eigen::Matrix3d X = Eigen::Map<const Eigen::Matrix3d>(null.matrixV().col(8).data());
  const Eigen::JacobiSVD<Eigen::Matrix3d> factors(X, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d b1 = factors.matrixU().col(0), b2 = factors.matrixV().col(0);

  std::vector<std::array<Eigen::Vector3d, 2>> starts{{b1, b2}};
  for (const auto& single :
       {direction_of(fit_axis_sara(input)), direction_of(fit_axis_mfha(input))}) {
    if (!single) continue;
    starts.push_back({*single, b2});
    starts.push_back({b1, *single});
  }
  // Every start gets a short run; only the lowest cost goes on to convergence (the starts that
  // lose rarely overtake after kScreenIterations, and finishing them all cost 6× the work).
  constexpr int kScreenIterations = 20;
  const int screen = std::min(kScreenIterations, options.max_iterations);
  Geometry best;
  int best_start = -1, iterations = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Geometry g = refine(data, start_from(poses, starts[i][0], starts[i][1]), screen);
    iterations += g.iterations;
    if (g.termination == ceres::FAILURE || !std::isfinite(g.cost)) continue;
    if (best_start < 0 || g.cost < best.cost) {
      best = g;
      best_start = static_cast<int>(i);
    }
  }
  if (best_start >= 0 && best.termination == ceres::NO_CONVERGENCE &&
      options.max_iterations > screen) {
    const Geometry finished = refine(data, best, options.max_iterations - screen);
    iterations += finished.iterations;
    if (finished.termination != ceres::FAILURE && std::isfinite(finished.cost)) best = finished;
  }
  diagnostics.push_back({"starts", static_cast<double>(starts.size())});
  diagnostics.push_back({"best_start", static_cast<double>(best_start)});
  if (best_start < 0) {
    return detail::failed_axis(data, fit_failure(FitStatus::numerical_failure,
                                                 "Ceres failed from every start", iterations));
  }
  const auto sign = [&](const Eigen::Vector3d& a, int joint) {
    const double change = best.theta.back()[joint] - best.theta.front()[joint];
    if (change != 0.0) return change > 0.0 ? a : Eigen::Vector3d(-a);
    Eigen::Index largest = 0;
    a.cwiseAbs().maxCoeff(&largest);
    return a[largest] < 0.0 ? Eigen::Vector3d(-a) : a;
  };
  const Axis3 first{detail::nearest_to({best.p1, best.a1}, data.reference), sign(best.a1, 0)};
  const Axis3 second{detail::nearest_to({best.p2, best.a2}, data.reference), sign(best.a2, 1)};
  const FitSummary summary =
      best.termination == ceres::CONVERGENCE
          ? fit_success("converged (Ceres LM, 3-D marker residuals)", iterations, best.cost)
          : fit_success("iteration limit reached", iterations, best.cost,
                        FitStatus::max_iterations);
  AxisFit fit;
  fit.summary = summary;
  fit.diagnostics = data.diagnostics;
  fit.diagnostics.insert(fit.diagnostics.end(), diagnostics.begin(), diagnostics.end());
  fit.axis = detail::to_input_frame(data, first);
  const Axis3 second_lab = detail::to_input_frame(data, second);
  DhFrame base;
  base.origin = fit.axis.point;
  base.z = fit.axis.direction;
  const Eigen::Vector3d reference = data.normalization.unapply(data.reference);
  const Eigen::Vector3d radial =
      (reference - base.origin) - base.z * base.z.dot(reference - base.origin);
  base.x = radial.norm() > 0.0 ? Eigen::Vector3d(radial.normalized())
                               : Eigen::Vector3d(plane_basis(base.z).col(0));
  // As identify_two_axes: even exact data give axes only to ~1e-12, so 1e-9 decides parallel
  // and intersecting.
  fit.second = SecondAxis{second_lab, dh_from_lines(base, second_lab, 1e-9, 1e-9).parameters};
  const double observations = static_cast<double>(data.kept() * data.markers);
  fit.rms_residual = std::sqrt(best.cost / observations) * data.normalization.scale;
  return fit;
}

}  // namespace arcid
