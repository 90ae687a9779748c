// The SVD route for constrained algebraic circle fits (internal; METHODS.md §1, Chernov's
// PrattSVD/HyperSVD): minimise 𝐀ᵀM𝐀 subject to 𝐀ᵀN𝐀 = 1 without forming M = ZᵀZ/n, whose
// condition number is the square of Z's.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"

namespace arcid::detail {

// Z = [z u v 1] of the normalized points (n×4).
Eigen::MatrixX4d algebraic_design_matrix(Points2 points, const Normalization2& normalization);

struct AlgebraicSolution {
  Eigen::Vector4d coeffs;  // (A, B, C, D) of A·z + B·u + C·v + D = 0, scaled so 𝐀ᵀN𝐀 = 1
  double eta;              // 𝐀ᵀM𝐀 (mean squared algebraic residual): the fit's objective
  bool exact;              // s₄/s₁ < 1e-12: the points lie on a circle (or line) to rounding
};

// `N` is the constraint matrix (symmetric, invertible, exactly one negative eigenvalue, as for
// Pratt and Hyper). std::nullopt when the generalized eigenproblem has no positive eigenvalue.
std::optional<AlgebraicSolution> solve_algebraic_svd(const Eigen::MatrixX4d& Z,
                                                     const Eigen::Matrix4d& N);

}  // namespace arcid::detail
