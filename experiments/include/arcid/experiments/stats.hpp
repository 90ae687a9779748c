// Summary statistics for Monte Carlo studies, with standard errors so a reader can tell which
// differences between methods are real.
#pragma once

#include <span>
#include <vector>

namespace arcid::exp {

struct SampleStats {
  int count = 0;
  double mean, se_mean;      // standard error σ̂/√n
  double median, se_median;  // distribution-free, from the order statistics (see stats.cpp)
  double rms;                // √(mean x²)
  double p10, p25, p75, p90;
  double min, max;
};

// NaN entries are an error of the caller; an empty sample gives count 0 and NaN statistics.
// +inf entries are allowed and stand for failed trials (an error larger than any measured one):
// then mean, se_mean and rms are +inf, and a quantile is +inf exactly when it reaches into the
// failures (the median stays finite while fewer than half of the trials failed).
SampleStats describe(std::span<const double> values);

// The all-trial statistics of an error magnitude: `finite` are the errors of the converged
// trials, and each of the `failures` failed trials counts as an infinite error.
SampleStats describe_with_failures(std::span<const double> finite, int failures);

// Binomial standard error √(p̃(1−p̃)/n) of a failure rate failures/trials, with the rate
// smoothed to p̃ = (failures + ½)/(trials + 1) so that "0 of n failed" does not get an SE of 0
// (which would make any other rate look significantly different from it).
double failure_rate_se(int failures, int trials);

// Linear-interpolation quantile (Hyndman & Fan type 7) of sorted data, p ∈ [0, 1]; +inf when
// it interpolates towards a +inf entry.
double quantile_sorted(std::span<const double> sorted, double p);

// Medians of χ²_k used to normalise q = eᵀ·KCR⁻¹·e (docs/methods.md §4.4): median χ²₃ = 2.366.
double chi_squared_median(int dof);

}  // namespace arcid::exp
