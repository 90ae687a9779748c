// arcid-bench: Google Benchmark suites built from the method registries (no macro per method).
//
//   circle2/<method>/<scenario>/<N>   every 2D fitter; scenarios arc60 (60° arc, σ = 0.06 R) and
//                                     full (full circle, σ = 0.01 R)
//   moments/<N>                       the reference kernel: one pass accumulating the centred
//                                     moments, the minimum work of any algebraic fit
//   plane/<method>/<N>                every plane fitter on a 60° arc in space (σ = 0.06 R)
//   circle3/<method>/<N>              every 3D circle fitter (svd plane) on the same arc
//   identify/ankle                    identify_two_axes on the simulated ankle protocol
//                                     (66 + 41 points, σ = 0.04 mm, svd + geometric3d)
//   axis/two-axis/sessions            the 2R fit on realistic circumductions (axis_bench.cpp)
//   mc/fitter-comparison/threads:<T>  Monte Carlo runner throughput (fits/s), 1, 2 and all threads
//   trial/<experiment>                one trial of every cell of fitter-comparison,
//   noise-arc-sweep,
//                                     identification-simulated, axis-methods (trials/CPU-second)
//   call/{direct,descriptor}/20       Kasa on 20 points called directly and through its registry
//                                     descriptor (a std::function): the cost of a callable `fit`
//
// The suites run over a MethodSet (arcid::bench::run_benchmarks), so a project's own methods are
// benchmarked like the built-in ones; arcid-bench runs them on the built-in set.
//
// Default run (< 5 minutes): --benchmark_min_time=0.1 unless given; iterative methods (Landau)
// only up to N = 10^4. The summary adds the median iterations of the geometric fits on the 60°
// arc over seeded trials.
//
// Inputs are built before the timed loop; results are DoNotOptimize'd; counters report accuracy
// and iterations; a failed fit is SkipWithError. After the run a summary table (time per fit,
// ns per point, ratio to moments/<N>) is printed and, with --summary=FILE.md, written as
// Markdown; --report_dir=DIR writes it as CSV with a manifest.json, the folder `arcid report`
// renders as its benchmark section. With --benchmark_repetitions the summary uses the medians.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "arcid/bench/benchmarks.hpp"
#include "arcid/core/file_io.hpp"
#include "arcid/core/lines.hpp"
#include "arcid/core/units.hpp"
#include "arcid/experiments/runner.hpp"
#include "arcid/experiments/study_trials.hpp"
#include "arcid/experiments/version.hpp"
#include "arcid/fitters/circle2/kasa.hpp"
#include "arcid/fitters/circle2/moments.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/generators/ankle_protocol.hpp"
#include "arcid/generators/arcs.hpp"
#include "bench_suites.hpp"

namespace {

using namespace arcid;

// The compiler flags of this build (CMAKE_CXX_FLAGS and the build type's), e.g. -march=native
// for the native preset.
constexpr const char* kCxxFlags = ARCID_BENCH_CXX_FLAGS;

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
// Default --benchmark_min_time (seconds) unless the caller gives one: 300+ benchmarks at the
// library default of 0.5 s would take well over the 5-minute budget of the default run.
constexpr const char* kDefaultMinTime = "--benchmark_min_time=0.1";
// The summary messages of an algebraic fit that took its one-pass route (the moment route of
// hyper, pratt, taubin, kasa, thomas; Riemann's one-pass sphere scatter; Karimäki's one-pass
// moments); any other message means the fit ran its accurate path.
bool took_one_pass_route(std::string_view message) {
  return message == "closed form (one-pass moments)" ||
         message == "closed form (sphere plane, one pass)" ||
         message == "closed form + first-order correction (one pass)" ||
         message == "closed form (uncorrected, one pass)";
}

// The scenario's arc with N points; trial t of the seed's stream (the benchmarks use trial 0 of
// seed 2026, the summary's statistics other seeds).
gen::Arc2Trial make_input(const Scenario2& s, int n, std::uint64_t seed = 2026,
                          std::uint64_t trial = 0) {
  gen::Arc2Spec spec;
  spec.circle = Circle2{{0.0, 0.0}, 1.0};
  const double span = s.span_deg == 360.0 ? 360.0 * (n - 1) / n : s.span_deg;
  spec.start = -0.5 * span * kRadiansPerDegree;
  spec.span = span * kRadiansPerDegree;
  spec.n = n;
  gen::Engine engine = gen::trial_engine(seed, static_cast<std::uint64_t>(n), trial);
  return gen::make_arc2_trial(spec, gen::NoiseModel::gaussian(s.sigma), engine);
}

// The 3D input: the arc60 scenario in space, R = 1 about a tilted axis away from the origin, so
// no fit benefits from an axis-aligned or centred frame.
gen::Arc3Trial make_input3(int n) {
  gen::Arc3Spec spec;
  spec.axis.point = Eigen::Vector3d(0.4, -0.7, 1.3);
  spec.axis.direction = Eigen::Vector3d(0.3, -0.5, 0.81).normalized();
  spec.point = spec.axis.point + spec.axis.direction.unitOrthogonal();
  spec.start_angle = -30.0 * kRadiansPerDegree;
  spec.span = 60.0 * kRadiansPerDegree;
  spec.n = n;
  gen::Engine engine = gen::trial_engine(2026, 3000 + static_cast<std::uint64_t>(n), 0);
  return gen::make_arc3_trial(spec, gen::NoiseModel::gaussian(kScenarios2[0].sigma), engine);
}

void register_circle2(std::span<const Circle2Method> methods) {
  for (const Circle2Method& m : methods) {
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
          state.counters["moment_route"] = took_one_pass_route(fit.summary.message);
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

// The cost of calling a fitter through its descriptor's std::function rather than directly: Kasa
// on 20 points (about the cheapest fit) makes the overhead as visible as it can be.
void register_call() {
  const Circle2Method& kasa = *find_circle2_method("kasa");
  const auto run = [](benchmark::State& state, const auto& fit) {
    const gen::Arc2Trial input = make_input(kScenarios2[0], 20);
    for (auto _ : state) {
      Circle2Fit result = fit(input.points);
      benchmark::DoNotOptimize(result);
    }
    state.SetItemsProcessed(state.iterations() * 20);
  };
  benchmark::RegisterBenchmark("call/direct/20", [run](benchmark::State& state) {
    run(state, [](Points2 p) { return fit_circle_kasa(p); });
  });
  benchmark::RegisterBenchmark("call/descriptor/20",
                               [run, &kasa](benchmark::State& state) { run(state, kasa.fit); });
}

// Counters: normal_error = angle (rad) between the fitted normal and the true axis.
void register_plane(std::span<const PlaneMethod> methods) {
  for (const PlaneMethod& m : methods) {
    for (const int n : kSizes) {
      if (n < m.min_points) continue;
      const std::string name = "plane/" + std::string(m.name) + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), [&m, n](benchmark::State& state) {
        const gen::Arc3Trial input = make_input3(n);
        PlaneFit fit;
        for (auto _ : state) {
          fit = m.fit(input.points);
          benchmark::DoNotOptimize(fit);
        }
        if (!fit.summary.output_written) {
          state.SkipWithError(std::string(to_string(fit.summary.status)).c_str());
          return;
        }
        state.counters["normal_error"] = angle_between_lines(fit.plane.normal, input.truth.normal);
        state.counters["iterations"] = fit.summary.iterations;
        state.SetItemsProcessed(state.iterations() * n);
      });
    }
  }
}

// Every 3D circle method with the default (svd) plane. Counters: centre error (/R), normal error
// (rad) and the circle step's iterations.
void register_circle3(std::span<const Circle3Method> methods) {
  const PlaneMethod& plane = *find_plane_method("svd");
  for (const Circle3Method& m : methods) {
    // projected:landau inherits Landau's ~10^4 sweeps on a 60° arc (see kMaxIterativeSize).
    const bool slow_iterative = m.circle2 != nullptr && m.family == MethodFamily::iterative;
    for (const int n : kSizes) {
      if (n < m.min_points) continue;
      if (slow_iterative && n > kMaxIterativeSize) continue;
      const std::string name = "circle3/" + m.name + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), [&m, &plane, n](benchmark::State& state) {
        const gen::Arc3Trial input = make_input3(n);
        Circle3Fit fit;
        for (auto _ : state) {
          fit = m.fit(input.points, plane.fit);
          benchmark::DoNotOptimize(fit);
        }
        if (!fit.summary.output_written) {
          state.SkipWithError(std::string(to_string(fit.summary.status)).c_str());
          return;
        }
        state.counters["center_error"] = (fit.circle.center - input.truth.center).norm();
        state.counters["normal_error"] = angle_between_lines(fit.circle.normal, input.truth.normal);
        state.counters["iterations"] = fit.summary.iterations;
        state.SetItemsProcessed(state.iterations() * n);
      });
    }
  }
}

// identify_two_axes on one simulated ankle-protocol trial with the defaults (svd plane,
// geometric3d circle, covariance propagation included). Counters: axis angle errors (deg),
// error of the common-normal length a (mm) and the iterations of both circle fits.
void register_identify() {
  benchmark::RegisterBenchmark("identify/ankle", [](benchmark::State& state) {
    const AnkleModel model;
    const gen::AnkleProtocolSpec protocol = gen::AnkleProtocolSpec::simulated();
    gen::Engine engine = gen::trial_engine(2026, 4000, 0);
    const gen::AnkleTrial trial = gen::make_ankle_trial(
        model, protocol, gen::NoiseModel::gaussian(gen::kAnkleSigmaModelUnits), engine);
    TwoAxisIdentification id;
    for (auto _ : state) {
      id = identify_two_axes(trial.dp.points, trial.ie.points);
      benchmark::DoNotOptimize(id);
    }
    if (!id.summary.ok()) {
      state.SkipWithError(std::string(to_string(id.summary.status)).c_str());
      return;
    }
    state.counters["uaj_angle_error_deg"] =
        angle_between_lines(id.uaj.axis.direction, trial.true_uaj.direction) / kRadiansPerDegree;
    state.counters["stj_angle_error_deg"] =
        angle_between_lines(id.stj.axis.direction, trial.true_stj.direction) / kRadiansPerDegree;
    state.counters["a_error_mm"] = std::abs(id.distance - std::abs(trial.true_uaj_to_stj.a));
    state.counters["iterations"] = id.uaj.fit.summary.iterations + id.stj.fit.summary.iterations;
    state.SetItemsProcessed(state.iterations() * (protocol.dp_count + protocol.ie_count));
  });
}

// The Monte Carlo runner's throughput on the fitter-comparison workload (60° arc, σ = 0.06,
// N ∈ {20, 50, 100}, every registered 2D fitter on each trial), run with run_trials directly so
// nothing is written to disk. fits/s counts method fits; wall time, since the work runs on
// OpenMP threads the benchmark thread's CPU clock does not see.
constexpr std::int64_t kMcTrials = 60;  // per scenario: 180 trials × methods fits per iteration
constexpr int kMcUnitSize = 10;         // 18 work units, enough to balance 2 threads

void register_mc(std::span<const Circle2Method> methods) {
  std::vector<int> thread_counts = {1, 2};
  const int all = exp::resolve_threads(exp::RunConfig{});
  if (all > 2) thread_counts.push_back(all);
  for (const int threads : thread_counts) {
    const std::string name = "mc/fitter-comparison/threads:" + std::to_string(threads);
    benchmark::RegisterBenchmark(
        name.c_str(),
        [threads, methods](benchmark::State& state) {
          exp::Study study;
          study.experiment = "bench-fitter-comparison";
          std::vector<gen::Arc2Spec> arcs;
          for (const int n : {20, 50, 100}) {
            study.scenarios.push_back({"arc60_n" + std::to_string(n), n, 0.06, {}});
            gen::Arc2Spec arc;
            arc.start = 60.0 * kRadiansPerDegree;
            arc.span = 60.0 * kRadiansPerDegree;
            arc.n = n;
            arcs.push_back(arc);
          }
          for (const Circle2Method& m : methods) study.methods.emplace_back(m.name);
          exp::RunConfig cfg;
          cfg.threads = threads;
          cfg.progress = false;
          cfg.unit_size = kMcUnitSize;
          const auto trial = [&](int s, std::int64_t t, std::span<exp::TrialRecord> out) {
            gen::Engine engine = gen::trial_engine(
                cfg.seed, exp::scenario_id(study.scenarios[s].name), static_cast<std::uint64_t>(t));
            const gen::Arc2Trial input = gen::make_arc2_trial(
                arcs[static_cast<std::size_t>(s)], gen::NoiseModel::gaussian(0.06), engine);
            for (std::size_t m = 0; m < out.size(); ++m) {
              const Circle2Fit fit = methods[m].fit(input.points);
              out[m].status = fit.summary.status;
              out[m].iterations = fit.summary.iterations;
              out[m].failed = !fit.summary.ok();
              out[m].center_error = (fit.circle.center - input.truth.center).norm();
            }
          };
          for (auto _ : state) {
            std::vector<exp::TrialRecord> records = exp::run_trials(study, kMcTrials, cfg, trial);
            benchmark::DoNotOptimize(records);
          }
          const double fits_per_iteration = static_cast<double>(kMcTrials) *
                                            static_cast<double>(study.scenarios.size()) *
                                            static_cast<double>(methods.size());
          state.counters["fits_per_second"] =
              benchmark::Counter(fits_per_iteration, benchmark::Counter::kIsIterationInvariantRate);
          state.counters["fits_per_iteration"] = fits_per_iteration;
          state.counters["threads"] = threads;
        })
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Unit(benchmark::kMillisecond);
  }
}

// The per-trial cost of each Monte Carlo experiment at its default size, through the very
// functions its runner calls per trial (arcid/experiments/study_trials.hpp): drawing the data,
// the KCR bound where the study computes one, every method's fit and the measurement. One
// iteration is one trial of every cell (trial index = iteration), so the mix of cells is the
// experiment's; trials_per_second is per CPU-second of the benchmark thread.
void set_trial_counters(benchmark::State& state, std::size_t cells, std::size_t methods) {
  const auto per_iteration = static_cast<double>(cells);
  state.counters["trials_per_second"] =
      benchmark::Counter(per_iteration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["trials_per_iteration"] = per_iteration;
  state.counters["methods"] = static_cast<double>(methods);
}

void register_trials(const MethodSet& methods) {
  for (const char* name : {"fitter-comparison", "noise-arc-sweep"}) {
    benchmark::RegisterBenchmark((std::string("trial/") + name).c_str(),
                                 [name, &methods](benchmark::State& state) {
                                   const std::vector<exp::Circle2Cell> cells =
                                       exp::circle2_cells(name, false);
                                   std::vector<exp::TrialRecord> out(methods.circle2.size());
                                   std::int64_t trial = 0;
                                   for (auto _ : state) {
                                     for (const exp::Circle2Cell& cell : cells) {
                                       exp::run_circle2_trial(cell, methods, 2026, trial, out);
                                     }
                                     benchmark::DoNotOptimize(out.data());
                                     ++trial;
                                   }
                                   set_trial_counters(state, cells.size(), out.size());
                                 })
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("trial/identification-simulated", [&methods](
                                                                     benchmark::State& state) {
    const std::vector<exp::AnkleCell> cells = exp::ankle_cells("identification-simulated");
    const exp::IdentificationTrials pipelines(methods);
    std::vector<exp::TrialRecord> out(pipelines.labels().size());
    std::int64_t trial = 0;
    for (auto _ : state) {
      for (const exp::AnkleCell& cell : cells) pipelines.run(cell, 2026, trial, out);
      benchmark::DoNotOptimize(out.data());
      ++trial;
    }
    set_trial_counters(state, cells.size(), out.size());
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("trial/axis-methods", [](benchmark::State& state) {
    const std::vector<exp::AxisMethodsCell> cells = exp::axis_methods_cells(false);
    const std::vector<exp::AxisContender> contenders = exp::axis_contenders();
    std::vector<exp::TrialRecord> out(contenders.size());
    std::int64_t trial = 0;
    for (auto _ : state) {
      for (const exp::AxisMethodsCell& cell : cells) {
        exp::run_axis_methods_trial(cell, contenders, 2026, trial, out);
      }
      benchmark::DoNotOptimize(out.data());
      ++trial;
    }
    set_trial_counters(state, cells.size(), out.size());
  })->Unit(benchmark::kMillisecond);
}

// Median iterations of every geometric fitter on the 60° arc (σ = 0.06, default Hyper start)
// over seeded trials: the convergence goal is a statistic over inputs, not one input, so
// it is computed here rather than read off the single-input benchmark counters.
constexpr int kIterationTrials = 201;  // odd: the median is one trial's count

struct IterationRow {
  std::string method;
  int n;
  int median;
  int max;
};

std::vector<IterationRow> geometric_iterations(std::span<const Circle2Method> methods) {
  std::vector<IterationRow> rows;
  for (const Circle2Method& m : methods) {
    if (m.family != MethodFamily::geometric) continue;
    for (const int n : {20, 100, 1000}) {
      std::vector<int> iterations;
      for (int t = 0; t < kIterationTrials; ++t) {
        const gen::Arc2Trial input =
            make_input(kScenarios2[0], n, 7, static_cast<std::uint64_t>(t));  // arc60
        const Circle2Fit fit = m.fit(input.points);
        if (fit.summary.ok()) iterations.push_back(fit.summary.iterations);
      }
      if (iterations.empty()) continue;
      std::sort(iterations.begin(), iterations.end());
      rows.push_back(
          {std::string(m.name), n, iterations[iterations.size() / 2], iterations.back()});
    }
  }
  return rows;
}

// How often the algebraic fits take the one-pass moment route on the benchmark's scenarios, over
// seeded trials of each (scenario, N): the rest fell back to the accurate (SVD or two-pass) path.
struct RouteRow {
  std::string method;
  std::string scenario;
  int n;
  int trials;
  int moment_route;
};

std::vector<RouteRow> moment_routes(std::span<const Circle2Method> methods) {
  std::vector<RouteRow> rows;
  for (const Circle2Method& m : methods) {
    if (m.family != MethodFamily::algebraic) continue;
    for (const Scenario2& s : kScenarios2) {
      for (const int n : kSizes) {
        if (n < m.min_points || n > 10000) continue;
        const int trials = n <= 1000 ? kIterationTrials : 21;
        RouteRow row{std::string(m.name), s.name, n, trials, 0};
        for (int t = 0; t < trials; ++t) {
          const gen::Arc2Trial input = make_input(s, n, 11, static_cast<std::uint64_t>(t));
          row.moment_route += took_one_pass_route(m.fit(input.points).summary.message);
        }
        rows.push_back(row);
      }
    }
  }
  return rows;
}

struct McRate {
  double fits_per_second;      // wall clock
  double fits_per_cpu_second;  // process CPU time, all threads together
};

// Collects every run so the summary can relate each fit to the reference kernel. CPU time, not
// wall time: on a shared, loaded machine wall time includes time the process was descheduled.
// Benchmarks that set UseRealTime (the Monte Carlo runner) report their fits/s counter instead.
// With repetitions the median aggregate (reported after the repetitions) replaces the values.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      const std::string name = r.run_name.str();
      const double to_ns = r.time_unit == benchmark::kNanosecond    ? 1.0
                           : r.time_unit == benchmark::kMicrosecond ? 1e3
                           : r.time_unit == benchmark::kMillisecond ? 1e6
                                                                    : 1e9;
      if (const auto it = r.counters.find("trials_per_iteration"); it != r.counters.end()) {
        trials_[name] = r.GetAdjustedCPUTime() * to_ns / it->second.value;
        continue;
      }
      if (const auto it = r.counters.find("fits_per_second"); it != r.counters.end()) {
        const double fits = r.counters.at("fits_per_iteration").value;
        mc_[name] = {it->second.value, fits / (r.GetAdjustedCPUTime() * to_ns * 1e-9)};
        continue;
      }
      ns_[name] = r.GetAdjustedCPUTime() * to_ns;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  [[nodiscard]] const std::map<std::string, double>& ns() const { return ns_; }
  [[nodiscard]] const std::map<std::string, McRate>& mc() const { return mc_; }
  // CPU ns per trial of each experiment's trial/<experiment> row.
  [[nodiscard]] const std::map<std::string, double>& trials() const { return trials_; }

 private:
  std::map<std::string, double> trials_;
  std::map<std::string, double> ns_;
  std::map<std::string, McRate> mc_;  // "mc/fitter-comparison/threads:1" sorts first
};

struct SummaryRow {
  std::string benchmark;
  double ns;
  double ns_per_point;  // NaN without a point count
  double ratio;         // to moments/<N>; NaN for benchmarks without a point count
};

// The last name component is N for every sized benchmark; each is related to the 2D moments
// kernel at the same N (for plane and 3D circle fits, the same number of points in space).
std::vector<SummaryRow> summary_rows(const std::map<std::string, double>& ns) {
  std::vector<SummaryRow> rows;
  for (const auto& [name, t] : ns) {
    const std::string n = name.substr(name.rfind('/') + 1);
    const bool sized = !n.empty() && n.find_first_not_of("0123456789") == std::string::npos;
    const auto ref = sized ? ns.find("moments/" + n) : ns.end();
    rows.push_back({name, t, sized ? t / std::stod(n) : std::nan(""),
                    ref == ns.end() ? std::nan("") : t / ref->second});
  }
  return rows;
}

std::string markdown(const std::vector<SummaryRow>& rows, const std::map<std::string, McRate>& mc,
                     const std::map<std::string, double>& trials,
                     const std::vector<IterationRow>& iterations,
                     const std::vector<RouteRow>& routes) {
  std::string out =
      "Build: " + std::string(exp::build_type()) + ", C++ flags `" + kCxxFlags + "`\n\n";
  out +=
      "| benchmark | CPU time per fit (ns) | ns per point | × moments kernel "
      "|\n|---|---|---|---|\n";
  char line[320];
  for (const SummaryRow& r : rows) {
    std::snprintf(line, sizeof line, "| %s | %.1f | %.2f | %.2f |\n", r.benchmark.c_str(), r.ns,
                  r.ns_per_point, r.ratio);
    out += line;
  }
  // Wall-clock speed-up over one thread, and parallel efficiency from process CPU time (which a
  // loaded machine does not distort: it shows the runner's own overhead, not the contention).
  if (!mc.empty()) {
    out +=
        "\n| Monte Carlo runner | fits/s (wall) | × 1 thread (wall) | fits per CPU-second | "
        "CPU efficiency vs 1 thread |\n|---|---|---|---|---|\n";
    const McRate& one = mc.begin()->second;
    for (const auto& [name, r] : mc) {
      std::snprintf(line, sizeof line, "| %s | %.0f | %.2f | %.0f | %.2f |\n", name.c_str(),
                    r.fits_per_second, r.fits_per_second / one.fits_per_second,
                    r.fits_per_cpu_second, r.fits_per_cpu_second / one.fits_per_cpu_second);
      out += line;
    }
  }
  if (!trials.empty()) {
    out +=
        "\n| experiment trial (default size, every method) | CPU ms per trial | trials per "
        "CPU-second |\n|---|---|---|\n";
    for (const auto& [name, ns] : trials) {
      std::snprintf(line, sizeof line, "| %s | %.3f | %.1f |\n", name.c_str(), ns * 1e-6, 1e9 / ns);
      out += line;
    }
  }
  out +=
      "\n| geometric fit (60° arc, σ = 0.06, Hyper start) | N | median iterations | max |\n"
      "|---|---|---|---|\n";
  for (const IterationRow& r : iterations) {
    std::snprintf(line, sizeof line, "| %s | %d | %d | %d |\n", r.method.c_str(), r.n, r.median,
                  r.max);
    out += line;
  }
  out +=
      "\n| algebraic fit | scenario | N | trials | one-pass moment route | fell back |\n"
      "|---|---|---|---|---|---|\n";
  for (const RouteRow& r : routes) {
    std::snprintf(line, sizeof line, "| %s | %s | %d | %d | %d | %d |\n", r.method.c_str(),
                  r.scenario.c_str(), r.n, r.trials, r.moment_route, r.trials - r.moment_route);
    out += line;
  }
  return out;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double one = std::nan(""), five = std::nan(""), fifteen = std::nan("");
  in >> one >> five >> fifteen;
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f", one, five, fifteen);
  return text;
}

// The folder `arcid report` renders as its benchmark section (reports/src/section_benchmarks.cpp):
// manifest.json, summary.csv, mc.csv, iterations.csv.
void write_report_dir(const std::filesystem::path& dir, const std::vector<SummaryRow>& rows,
                      const std::map<std::string, McRate>& mc,
                      const std::vector<IterationRow>& iterations, const std::string& command,
                      const std::string& load_before, double wall_s) {
  std::ostringstream summary;
  summary.precision(6);
  summary << "benchmark,cpu_ns_per_fit,ns_per_point,ratio_to_moments\n";
  for (const SummaryRow& r : rows) {
    summary << r.benchmark << ',' << r.ns << ',' << r.ns_per_point << ',' << r.ratio << '\n';
  }
  std::ostringstream mc_csv;
  mc_csv << "benchmark,fits_per_second_wall,fits_per_cpu_second\n";
  for (const auto& [name, r] : mc) {
    mc_csv << name << ',' << r.fits_per_second << ',' << r.fits_per_cpu_second << '\n';
  }
  std::ostringstream it_csv;
  it_csv << "method,n,median_iterations,max_iterations\n";
  for (const IterationRow& r : iterations) {
    it_csv << r.method << ',' << r.n << ',' << r.median << ',' << r.max << '\n';
  }
  write_file_atomic(dir / "summary.csv", summary.str());
  write_file_atomic(dir / "mc.csv", mc_csv.str());
  write_file_atomic(dir / "iterations.csv", it_csv.str());
  const nlohmann::ordered_json details = {{"command", command},
                                          {"load_average_before", load_before},
                                          {"load_average_after", load_average()},
                                          {"cxx_flags", kCxxFlags}};
  exp::write_manifest(
      dir,
      exp::ManifestHeader{"benchmarks",
                          "new: speed of every fitter against the one-pass moments kernel", 2026, 1,
                          1},
      details, {"summary.csv", "mc.csv", "iterations.csv"}, wall_s);
}

}  // namespace

namespace arcid::bench {

int run_benchmarks(int argc, char** argv, const MethodSet& methods) {
  const auto start = std::chrono::steady_clock::now();
  const std::string load_before = load_average();
  std::string summary_path;
  std::string report_dir;
  std::string command = "arcid-bench";
  std::vector<char*> args;
  bool min_time_given = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (i > 0) command += " " + a;
    if (a.rfind("--summary=", 0) == 0) {
      summary_path = a.substr(10);
    } else if (a.rfind("--report_dir=", 0) == 0) {
      report_dir = a.substr(13);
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
  const std::vector<Circle3Method> circle3 = methods.circle3();
  register_moments();
  register_call();
  register_circle2(methods.circle2);
  register_plane(methods.plane);
  register_circle3(circle3);
  register_identify();
  register_axis();
  register_mc(methods.circle2);
  register_trials(methods);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const std::vector<SummaryRow> rows = summary_rows(reporter.ns());
  const std::vector<IterationRow> iterations = geometric_iterations(methods.circle2);
  const std::string table =
      markdown(rows, reporter.mc(), reporter.trials(), iterations, moment_routes(methods.circle2));
  std::fputs(table.c_str(), stdout);
  if (!summary_path.empty()) write_file_atomic(summary_path, table);
  if (!report_dir.empty()) {
    write_report_dir(
        report_dir, rows, reporter.mc(), iterations, command, load_before,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace arcid::bench
