// arcid-bench: the benchmark suites on the built-in methods.
#include "arcid/bench/benchmarks.hpp"

int main(int argc, char** argv) { return arcid::bench::run_benchmarks(argc, argv); }
