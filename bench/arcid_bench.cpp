// arcid-bench: Google Benchmark suites built from the method registries (no macro per method).
//
//   circle2/<method>/<scenario>/<N>   every 2D fitter; scenarios arc60 (60° arc, σ = 0.06 R) and
//                                     full (full circle, σ = 0.01 R)
//   moments/<N>                       the reference kernel: one pass accumulating the centred
//                                     moments, the minimum work of any algebraic fit
//
// Inputs are built before the timed loop; results are DoNotOptimize'd; counters report accuracy
// (centre error / R) and iterations; a failed fit is SkipWithError. After the run a summary
// table (time per fit, ns per point, ratio to moments/<N>) is printed and, with
// --summary=FILE.md, written for the report.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "arcid/fitters/circle2/moments.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/generators/arcs.hpp"

namespace {

using namespace arcid;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Scenario2 {
  const char* name;
  double span_deg;
  double sigma;
};
constexpr Scenario2 kScenarios2[] = {{"arc60", 60.0, 0.06}, {"full", 360.0, 0.01}};
constexpr int kSizes[] = {3, 8, 20, 66, 100, 1000, 10000, 100000};
// Iterative (non-optimiser) methods such as Landau take ~10^4 sweeps on the 60° arc, i.e. ~10 s
// per fit at N = 10^5; above this size they are skipped so the default run stays under 5 minutes.
constexpr int kMaxIterativeSize = 10000;
// Default --benchmark_min_time (seconds) unless the caller gives one: 168+ benchmarks at the
// library default of 0.5 s would take well over the 5-minute budget of the default run.
constexpr const char* kDefaultMinTime = "--benchmark_min_time=0.1";

gen::Arc2Trial make_input(const Scenario2& s, int n) {
  gen::Arc2Spec spec;
  spec.circle = Circle2{{0.0, 0.0}, 1.0};
  const double span = s.span_deg == 360.0 ? 360.0 * (n - 1) / n : s.span_deg;
  spec.start = -0.5 * span * kDeg;
  spec.span = span * kDeg;
  spec.n = n;
  gen::Engine engine = gen::trial_engine(2026, static_cast<std::uint64_t>(n), 0);
  return gen::make_arc2_trial(spec, gen::NoiseModel::gaussian(s.sigma), engine);
}

void register_circle2() {
  for (const Circle2Method& m : circle2_methods()) {
    for (const Scenario2& s : kScenarios2) {
      for (const int n : kSizes) {
        if (n < m.min_points) continue;
        if (m.family == MethodFamily::iterative && n > kMaxIterativeSize) continue;
        const std::string name =
            "circle2/" + std::string(m.name) + "/" + s.name + "/" + std::to_string(n);
        benchmark::RegisterBenchmark(name.c_str(), [&m, s, n](benchmark::State& state) {
          const gen::Arc2Trial input = make_input(s, n);
          Circle2Fit fit;
          for (auto _ : state) {
            fit = m.fit(input.points);
            benchmark::DoNotOptimize(fit);
          }
          if (!fit.summary.output_written) {
            state.SkipWithError(std::string(to_string(fit.summary.status)).c_str());
            return;
          }
          state.counters["center_error"] = (fit.circle.center - input.truth.center).norm();
          state.counters["iterations"] = fit.summary.iterations;
          state.SetItemsProcessed(state.iterations() * n);
        });
      }
    }
  }
}

void register_moments() {
  for (const int n : kSizes) {
    const std::string name = "moments/" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), [n](benchmark::State& state) {
      const gen::Arc2Trial input = make_input(kScenarios2[0], n);
      const Normalization2 norm = compute_normalization<2>(input.points);
      for (auto _ : state) {
        CircleMoments m = compute_circle_moments(input.points, norm);
        benchmark::DoNotOptimize(m);
      }
      state.SetItemsProcessed(state.iterations() * n);
    });
  }
}

// Collects every run so the summary can relate each fit to the reference kernel. CPU time, not
// wall time: on a shared, loaded machine wall time includes time the process was descheduled.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (!r.error_occurred && r.run_type == Run::RT_Iteration) {
        ns_[r.benchmark_name()] =
            r.GetAdjustedCPUTime() * (r.time_unit == benchmark::kNanosecond    ? 1.0
                                      : r.time_unit == benchmark::kMicrosecond ? 1e3
                                      : r.time_unit == benchmark::kMillisecond ? 1e6
                                                                               : 1e9);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  [[nodiscard]] const std::map<std::string, double>& ns() const { return ns_; }

 private:
  std::map<std::string, double> ns_;
};

std::string summary_table(const std::map<std::string, double>& ns) {
  std::string out =
      "| benchmark | CPU time per fit (ns) | ns per point | × moments kernel "
      "|\n|---|---|---|---|\n";
  char line[256];
  for (const auto& [name, t] : ns) {
    const auto last = name.rfind('/');
    const std::string n = name.substr(last + 1);
    const auto ref = ns.find("moments/" + n);
    const double ratio = ref == ns.end() ? std::nan("") : t / ref->second;
    std::snprintf(line, sizeof line, "| %s | %.1f | %.2f | %.2f |\n", name.c_str(), t,
                  t / std::stod(n), ratio);
    out += line;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string summary_path;
  std::vector<char*> args;
  bool min_time_given = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--summary=", 0) == 0) {
      summary_path = a.substr(10);
    } else {
      min_time_given = min_time_given || a.rfind("--benchmark_min_time", 0) == 0;
      args.push_back(argv[i]);
    }
  }
  std::string min_time_arg = kDefaultMinTime;
  if (!min_time_given) args.push_back(min_time_arg.data());
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  register_moments();
  register_circle2();
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const std::string table = summary_table(reporter.ns());
  std::fputs(table.c_str(), stdout);
  if (!summary_path.empty()) std::ofstream(summary_path) << table;
  benchmark::Shutdown();
  return 0;
}
