// The benchmark suites of arcid-bench as a library function, so that a project's own methods
// are benchmarked exactly like the built-in ones (examples/consumer does this).
#pragma once

#include "arcid/fitters/registry.hpp"

namespace arcid::bench {

// Registers and runs every suite over `methods` (circle2/<method>/..., plane/<method>/<N>,
// circle3/<method>/<N> for methods.circle3(), the MC throughput with methods.circle2), then
// prints the summary table. `argv` takes Google Benchmark's flags (--benchmark_filter=...) plus
// --summary=FILE.md and --report_dir=DIR. Returns the process exit code (2: unknown flag).
// Google Benchmark allows one such run per process.
int run_benchmarks(int argc, char** argv, const MethodSet& methods = {});

}  // namespace arcid::bench
