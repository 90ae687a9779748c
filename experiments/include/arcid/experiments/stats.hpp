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

// NaN entries are an error of the caller (failed trials are filtered before); an empty sample
// gives count 0 and NaN statistics.
SampleStats describe(std::span<const double> values);

// Linear-interpolation quantile (Hyndman & Fan type 7) of sorted data, p ∈ [0, 1].
double quantile_sorted(std::span<const double> sorted, double p);

// Medians of χ²_k used to normalise q = eᵀ·KCR⁻¹·e (docs/methods.md §4.4): median χ²₃ = 2.366.
double chi_squared_median(int dof);

}  // namespace arcid::exp
