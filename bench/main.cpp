// arcid-bench: the benchmark suites on the built-in methods.
#include "arcid/bench/benchmarks.hpp"
#include "arcid/fitters/solver_logging.hpp"

int main(int argc, char** argv) {
  arcid::quiet_solver_warnings();
  return arcid::bench::run_benchmarks(argc, argv);
}
