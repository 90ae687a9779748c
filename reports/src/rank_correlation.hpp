// Internal: Spearman's rank correlation for the report's findings.
#pragma once

#include <span>
#include <vector>

namespace arcid::reports {

// Ranks 1..n of the values, ties given the mean of the ranks they span (mid-ranks).
std::vector<double> mid_ranks(std::span<const double> values);

// Spearman's ρ: the Pearson correlation of the mid-ranks of x and y (exact with ties, where
// 1 − 6Σd²/(n(n²−1)) is not). NaN when the sizes differ, n < 2, or either variable is constant.
double spearman_rho(std::span<const double> x, std::span<const double> y);

}  // namespace arcid::reports
