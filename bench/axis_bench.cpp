// axis/two-axis/sessions: the simultaneous 2R fit on the realistic circumductions of the
// axis-methods experiment's baseline cell (40° arcs, σ 0.4 mm, 4-marker foot plate, 40 poses),
// the cost that dominates that experiment. One benchmark iteration fits kSessions trials (the
// fit's cost varies from trial to trial); counters: identifications per second, the mean
// iterations (all starts) and the share of trials whose status is not ok.
#include <benchmark/benchmark.h>

#include <vector>

#include "arcid/experiments/axis_methods.hpp"
#include "arcid/experiments/runner.hpp"
#include "arcid/fitters/axis/two_axis_fit.hpp"
#include "bench_suites.hpp"

namespace arcid::bench {

namespace {
constexpr int kSessions = 8;
}  // namespace

void register_axis() {
  benchmark::RegisterBenchmark("axis/two-axis/sessions", [](benchmark::State& state) {
    const exp::AxisMethodsCell cell = exp::axis_methods_cells(false).front();
    std::vector<exp::AxisMethodsTrial> trials;
    for (int t = 0; t < kSessions; ++t) {
      trials.push_back(exp::make_axis_methods_trial(cell, exp::RunConfig{}.seed, t));
    }
    double iterations = 0.0, not_ok = 0.0;
    for (auto _ : state) {
      iterations = 0.0;
      not_ok = 0.0;
      for (const exp::AxisMethodsTrial& t : trials) {
        const AxisFit fit = fit_axis_two_axis({.distal = &t.combined.plate});
        iterations += fit.summary.iterations;
        not_ok += fit.summary.ok() ? 0.0 : 1.0;
        benchmark::DoNotOptimize(fit);
      }
    }
    state.counters["identifications"] =
        benchmark::Counter(kSessions, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["mean_iterations"] = iterations / kSessions;
    state.counters["not_ok_share"] = not_ok / kSessions;
  });
}

}  // namespace arcid::bench
