// The SVD route for constrained algebraic circle fits (internal; docs/methods.md §1.3, Chernov's
// PrattSVD/HyperSVD): minimise 𝐀ᵀM𝐀 subject to 𝐀ᵀN𝐀 = 1 without forming M = ZᵀZ/n, whose
// condition number is the square of Z's.
//
// Z = [z u v 1] (n×4) of the normalized points is never stored: its rows are streamed, in
// blocks of kAlgebraicBlockRows on the stack, through a Householder QR that keeps only the 4×4
// triangular factor R (Golub & Van Loan, Matrix Computations, 4th ed., §6.5.3: adding rows to a
// QR factorization). Z = Q·R with orthonormal Q, so R has Z's singular values and right singular
// vectors, and Householder QR is backward stable: the SVD of R is as accurate as the SVD of Z
// (Eigen's JacobiSVD of a tall matrix is itself QR, then the SVD of R). Chosen over a reusable
// per-thread n×4 buffer because it needs no memory that grows with n (no heap allocation, no
// thread-local state, no page faults at large n) and reads each point once.
#pragma once

#include <Eigen/Core>

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid::detail {

// Rows per stack block: 64 × 4 doubles (2 KiB) fit in L1 and make each reflector a vectorised
// loop long enough to hide its set-up.
inline constexpr int kAlgebraicBlockRows = 64;

// A block of rows of an n×4 matrix, column-major (columns contiguous).
using RowBlock4 = Eigen::Matrix<double, kAlgebraicBlockRows, 4>;

// Householder QR of [R; B.topRows(m)] into the upper triangular R (B is overwritten): adds m
// rows to the factorization. Only R's row j and B's rows take part in the j-th reflector.
void absorb_block(Eigen::Matrix4d& R, RowBlock4& B, Eigen::Index m);

// The R factor of Z = [z − z_shift, u, v, 1] for the normalized points (u, v) and z = u² + v².
struct AlgebraicRFactor {
  Eigen::Matrix4d R;  // upper triangular, ZᵀZ = RᵀR (diagonal signs arbitrary)
  double z_mean;      // mean of z − z_shift
  Eigen::Index n;     // number of rows
};
AlgebraicRFactor algebraic_r_factor(Points2 points, const Normalization2& normalization,
                                    double z_shift = 0.0);

// The fit minimising 𝐀ᵀM𝐀 subject to 𝐀ᵀN𝐀 = 1 from the R factor of Z = [z u v 1] (z_shift = 0),
// as a circle in normalized coordinates: fit_success with final_cost η = 𝐀ᵀM𝐀 (mean squared
// algebraic residual), or numerical_failure when the generalized eigenproblem has no positive
// eigenvalue. `N` is the constraint matrix (symmetric, invertible, exactly one negative
// eigenvalue, as for Pratt and Hyper).
Circle2Fit fit_constrained_algebraic(const AlgebraicRFactor& factor, const Eigen::Matrix4d& N);

}  // namespace arcid::detail
