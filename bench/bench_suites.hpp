// Benchmark suites kept in their own files (internal to arcid-bench): each registers its
// benchmarks with Google Benchmark; run_benchmarks calls them.
#pragma once

namespace arcid::bench {

// axis/two-axis/sessions (axis_bench.cpp).
void register_axis();

}  // namespace arcid::bench
