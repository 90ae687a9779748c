#include "arcid/fitters/two_axis_identification.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>

#include "arcid/core/residuals.hpp"

namespace arcid {
namespace {

const PlaneMethod& plane_or_default(const PlaneMethod* plane) {
  return plane != nullptr ? *plane : *find_plane_method("svd");
}
const Circle3Method& circle_or_default(const Circle3Method* circle) {
  return circle != nullptr ? *circle : *find_circle3_method("geometric3d");
}

// Circle from the 6 parameters of circle3_jacobian, about a reference circle (t = 0 ⇔ its normal).
Circle3 perturbed_circle(const Circle3& reference, const Eigen::Matrix<double, 6, 1>& x) {
  const Eigen::Vector3d n0 = reference.normal.normalized();
  const Eigen::Matrix<double, 3, 2> e = plane_basis(n0);
  Circle3 c;
  c.center = x.head<3>();
  c.normal = (n0 + e * x.segment<2>(3)).normalized();
  c.radius = x[5];
  return c;
}

Eigen::Matrix<double, 6, 1> circle_parameters(const Circle3& c) {
  Eigen::Matrix<double, 6, 1> x;
  x << c.center, 0.0, 0.0, c.radius;
  return x;
}

// Direction of `v` orthogonal to the unit `axis`, normalised (zero if v is along the axis).
Eigen::Vector3d radial_direction(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d r = v - axis * axis.dot(v);
  const double norm = r.norm();
  return norm > 0.0 ? Eigen::Vector3d(r / norm) : Eigen::Vector3d::Zero();
}

struct Chain {
  CommonNormal common_normal;
  DhFrame base;
  std::array<DhParameters, 2> dh{};
};

Chain build_chain(const Axis3& uaj, const Axis3& stj, double stj_radius,
                  const Eigen::Vector3d& marker, const TwoAxisOptions& options) {
  Chain chain;
  chain.common_normal =
      common_normal(uaj, stj, options.parallel_tolerance, options.intersect_tolerance);
  chain.base.origin = uaj.point;
  chain.base.z = uaj.direction;
  chain.base.x = radial_direction(marker - uaj.point, uaj.direction);
  if (chain.base.x.isZero()) {  // marker on the UAJ: any x₀ ⊥ z₀ will do
    chain.base.x = plane_basis(uaj.direction).col(0);
  }
  const DhStep row0 =
      dh_from_lines(chain.base, stj, options.parallel_tolerance, options.intersect_tolerance);
  chain.dh[0] = row0.parameters;
  const DhFrame& f1 = row0.next;
  DhParameters& row1 = chain.dh[1];
  row1.d = f1.z.dot(stj.point - f1.origin);
  row1.a = stj_radius;
  const Eigen::Vector3d x2 = radial_direction(marker - stj.point, f1.z);
  row1.theta = std::atan2(f1.x.cross(x2).dot(f1.z), f1.x.dot(x2));
  row1.alpha = 0.0;
  return chain;
}

constexpr int kDerived = 10;  // angle, distance, row 0 (θ, d, a, α), row 1 (θ, d, a, α)

Eigen::Matrix<double, kDerived, 1> derived(const Chain& c) {
  Eigen::Matrix<double, kDerived, 1> v;
  v << c.common_normal.angle, c.common_normal.distance, c.dh[0].theta, c.dh[0].d, c.dh[0].a,
      c.dh[0].alpha, c.dh[1].theta, c.dh[1].d, c.dh[1].a, c.dh[1].alpha;
  return v;
}

// Angles (entries 2, 5, 6, 9) differ modulo 2π.
Eigen::Matrix<double, kDerived, 1> difference(const Eigen::Matrix<double, kDerived, 1>& a,
                                              const Eigen::Matrix<double, kDerived, 1>& b) {
  Eigen::Matrix<double, kDerived, 1> d = a - b;
  for (const int i : {2, 5, 6, 9}) d[i] = std::remainder(d[i], 2.0 * std::numbers::pi);
  return d;
}

}  // namespace

Axis3 axis_from_circle(const Circle3& circle, Points3 points) {
  Axis3 axis{circle.center, circle.normal.normalized()};
  double turn = 0.0;
  for (Eigen::Index i = 0; i + 1 < points.cols(); ++i) {
    turn += (points.col(i) - circle.center)
                .cross(points.col(i + 1) - circle.center)
                .dot(axis.direction);
  }
  if (turn < 0.0) axis.direction = -axis.direction;
  return axis;
}

AxisEstimate estimate_axis(Points3 points, const PlaneMethod* plane, const Circle3Method* circle) {
  AxisEstimate est;
  est.fit = circle_or_default(circle).fit(points, plane_or_default(plane).fit);
  if (!est.fit.summary.output_written) return est;
  const Circle3& c = est.fit.circle;
  est.axis = axis_from_circle(c, points);
  const Eigen::MatrixXd J = circle3_jacobian(points, c);
  est.observability = analyze_jacobian(J);
  const Eigen::Index dof = 2 * points.cols() - 6;
  if (dof <= 0) return est;
  const Eigen::VectorXd d = circle3_distances(points, c);  // √(h² + (ρ − R)²) per point
  const double sigma2 = d.squaredNorm() / static_cast<double>(dof);
  est.noise_sigma = std::sqrt(sigma2);
  // (JᵀJ)⁻¹ through the SVD of J (no normal equations); rank deficiency leaves it NaN.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (!(s[5] > ObservabilityOptions{}.relative_rank_tolerance * s[0])) return est;
  const Eigen::MatrixXd V = svd.matrixV();
  est.covariance = sigma2 * V * s.cwiseInverse().cwiseAbs2().asDiagonal() * V.transpose();
  est.direction_sd = std::sqrt(est.covariance(3, 3) + est.covariance(4, 4));
  est.point_sd = std::sqrt(est.covariance.topLeftCorner<3, 3>().trace());
  return est;
}

TwoAxisIdentification identify_two_axes(Points3 dorsi_plantarflexion, Points3 inversion_eversion,
                                        const TwoAxisOptions& options) {
  TwoAxisIdentification out;
  if (const OptionsError bad = options.validate()) {
    out.summary = fit_failure(FitStatus::invalid_options, *bad);
    return out;
  }
  out.uaj = estimate_axis(dorsi_plantarflexion, options.plane, options.circle);
  out.stj = estimate_axis(inversion_eversion, options.plane, options.circle);
  if (!out.uaj.fit.summary.output_written) {
    out.summary = fit_failure(out.uaj.fit.summary.status,
                              "the dorsi/plantarflexion (UAJ) arc could not be fitted");
    return out;
  }
  if (!out.stj.fit.summary.output_written) {
    out.summary = fit_failure(out.stj.fit.summary.status,
                              "the inversion/eversion (STJ) arc could not be fitted");
    return out;
  }
  if (options.neutral_index >= inversion_eversion.cols()) {
    out.summary = fit_failure(FitStatus::invalid_options,
                              "neutral_index is beyond the inversion/eversion points");
    return out;
  }
  Eigen::Index neutral = options.neutral_index;
  if (neutral < 0) circle3_distances(inversion_eversion, out.uaj.fit.circle).minCoeff(&neutral);
  out.neutral_marker = inversion_eversion.col(neutral);

  const double uaj_sign = out.uaj.axis.direction.dot(out.uaj.fit.circle.normal) < 0 ? -1.0 : 1.0;
  const double stj_sign = out.stj.axis.direction.dot(out.stj.fit.circle.normal) < 0 ? -1.0 : 1.0;
  auto chain_at = [&](const Eigen::Matrix<double, 12, 1>& x) {
    const Circle3 u = perturbed_circle(out.uaj.fit.circle, x.head<6>());
    const Circle3 s = perturbed_circle(out.stj.fit.circle, x.tail<6>());
    return build_chain(Axis3{u.center, uaj_sign * u.normal}, Axis3{s.center, stj_sign * s.normal},
                       s.radius, out.neutral_marker, options);
  };
  Eigen::Matrix<double, 12, 1> x0;
  x0 << circle_parameters(out.uaj.fit.circle), circle_parameters(out.stj.fit.circle);
  const Chain chain = chain_at(x0);
  out.common_normal = chain.common_normal;
  out.angle = chain.common_normal.angle;
  out.distance = chain.common_normal.distance;
  out.base = chain.base;
  if (chain.common_normal.kind == LinePairKind::coincident) {
    // One line twice: no common normal, no second joint.
    out.summary = fit_failure(FitStatus::degenerate_input,
                              "the two arcs give the same axis (the same arc twice?): no 2R chain");
    return out;
  }
  out.dh = chain.dh;

  // Linearised propagation: G (10×12) by central differences, Σ = diag(Σ_uaj, Σ_stj).
  Eigen::Matrix<double, 12, 12> cov = Eigen::Matrix<double, 12, 12>::Zero();
  cov.topLeftCorner<6, 6>() = out.uaj.covariance;
  cov.bottomRightCorner<6, 6>() = out.stj.covariance;
  if (cov.allFinite()) {
    Eigen::Matrix<double, kDerived, 12> G;
    for (int k = 0; k < 12; ++k) {
      const bool tilt = (k % 6 == 3) || (k % 6 == 4);
      const double radius = k < 6 ? out.uaj.fit.circle.radius : out.stj.fit.circle.radius;
      const double h = options.relative_step * (tilt ? 1.0 : radius);
      Eigen::Matrix<double, 12, 1> plus = x0, minus = x0;
      plus[k] += h;
      minus[k] -= h;
      G.col(k) = difference(derived(chain_at(plus)), derived(chain_at(minus))) / (2.0 * h);
    }
    const Eigen::Matrix<double, kDerived, 1> sd =
        (G * cov * G.transpose()).diagonal().cwiseMax(0.0).cwiseSqrt();
    out.angle_sd = sd[0];
    out.distance_sd = sd[1];
    out.dh_sd[0] = {sd[2], sd[3], sd[4], sd[5]};
    out.dh_sd[1] = {sd[6], sd[7], sd[8], sd[9]};
    if (chain.common_normal.kind == LinePairKind::parallel) {
      // θ₀ and d₀ are fixed by convention (lines.hpp), not by the data: no uncertainty.
      out.dh_sd[0].theta = kNaN;
      out.dh_sd[0].d = kNaN;
    }
  } else {
    for (auto& row : out.dh_sd) row = {kNaN, kNaN, kNaN, kNaN};
  }
  const bool both_ok = out.uaj.fit.summary.ok() && out.stj.fit.summary.ok();
  const bool uncertain = !cov.allFinite();
  const bool too_few = dorsi_plantarflexion.cols() <= 3 || inversion_eversion.cols() <= 3;
  const bool parallel = chain.common_normal.kind == LinePairKind::parallel;
  out.summary = !both_ok
                    ? fit_success("an arc fit did not converge", 0, kNaN, FitStatus::max_iterations)
                : parallel ? fit_success(
                                 "both axes identified; they are parallel, so theta and d of the "
                                 "UAJ->STJ row are a convention (d = 0), without uncertainty",
                                 0, kNaN)
                : too_few ? fit_success(
                                "both axes identified, without uncertainties: an arc of 3 points "
                                "leaves no residual to estimate the noise from",
                                0, kNaN)
                : uncertain ? fit_success(
                                  "both axes identified, without uncertainties: a circle's "
                                  "Jacobian is rank deficient",
                                  0, kNaN)
                            : fit_success("both axes identified", 0, kNaN);
  return out;
}

}  // namespace arcid
