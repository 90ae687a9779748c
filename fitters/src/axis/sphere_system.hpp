// The algebraic sphere/axis system of Gamage & Lasenby 2002 shared by gl and bcls (internal).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "axis_data.hpp"

namespace arcid::detail {

// A = 2 Σ_m cov_m, b = Σ_m (mean_k v q − mean_k v · mean_k q), q = ‖v‖² (GL 2002 eqs. 5–7),
// over each marker's present observations; markers with fewer than 2 are left out.
struct SphereSystem {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::vector<Eigen::Matrix3Xd> markers;          // the observations used, per marker
  Eigen::Vector3d axis{kNaN, kNaN, kNaN};         // eigenvector of A's smallest eigenvalue
  Eigen::Vector3d eigenvalues{kNaN, kNaN, kNaN};  // ascending
  Eigen::Matrix3d eigenvectors;
};

// Builds the system and its eigen-decomposition; degenerate_input when nothing moves (A = 0)
// or every marker moves along one line (second eigenvalue ≤ 1e-10 of the largest: no curvature
// fixes a centre; 1e-10 sits far above rounding, ~1e-16, and below a 0.1° arc's ~1e-7).
FitSummary build_sphere_system(const AxisData& data, SphereSystem& system);

// prepare_axis_data (point-based, after the options check: gl, without options, passes nullopt)
// then build_sphere_system: gl's and bcls's common start.
FitSummary prepare_sphere_system(const AxisInput& input, const OptionsError& options_error,
                                 AxisData& data, SphereSystem& system);

// The hinge solution of A c = rhs: the pseudo-inverse without the axis direction.
Eigen::Vector3d hinge_centre(const SphereSystem& system, const Eigen::Vector3d& rhs);

// s_min/s_max of A, ≥ 0 (rounding can make the smallest eigenvalue of a PSD matrix −1e-17).
double hinge_index(const SphereSystem& system);

// U = Σ_m Σ_k (‖v_mk − c‖² − r_m²)² with r_m² = mean_k ‖v_mk − c‖² (GL 2002 eq. 4).
double sphere_cost(const SphereSystem& system, const Eigen::Vector3d& c);

}  // namespace arcid::detail
