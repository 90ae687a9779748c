// adversarial — new: every registered 2D, plane and 3D circle method on the adversarial
// corpus (experiments/adversarial_corpus.hpp), one row per method × case: the status, whether it
// meets the case's expected outcome, the errors against the truth, and the wall time of the fit.
// Deterministic: no trials; the corpus has its own fixed seed.
#include <chrono>

#include "arcid/experiments/adversarial_corpus.hpp"
#include "arcid/experiments/output.hpp"
#include "experiments_list.hpp"

namespace arcid::exp {

std::vector<AdversarialRow> run_adversarial(const MethodSet& methods,
                                            const CorpusOptions& options) {
  std::vector<AdversarialRow> rows;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto row = [&](const char* family, std::string_view method, const std::string& name,
                       Eigen::Index points, const Expectation& e, const FitSummary& s, Verdict v,
                       double t) {
    rows.push_back({family, std::string(method), name, points, e, s, std::move(v), t});
  };
  for (const AdversarialCase2& c : circle2_corpus(options)) {
    for (const Circle2Method& m : methods.circle2) {
      const Expectation e = expectation_for(c, m);
      const auto t0 = Clock::now();
      const Circle2Fit fit = m.fit(c.points);
      const double t = seconds(t0);
      row("circle2", m.name, c.name, c.points.cols(), e, fit.summary, judge(c, e, fit), t);
    }
  }
  const std::vector<Circle3Method> circle3 = methods.circle3();
  const PlaneMethod& svd = *find_plane_method("svd");
  for (const AdversarialCase3& c : circle3_corpus(options)) {
    for (const PlaneMethod& m : methods.plane) {
      const Expectation e = expectation_for(c, m);
      const auto t0 = Clock::now();
      const PlaneFit fit = m.fit(c.points);
      const double t = seconds(t0);
      row("plane", m.name, c.name, c.points.cols(), e, fit.summary, judge(c, e, fit), t);
    }
    for (const Circle3Method& m : circle3) {
      const Expectation e = expectation_for(c, m);
      const auto t0 = Clock::now();
      const Circle3Fit fit = m.fit(c.points, svd.fit);
      const double t = seconds(t0);
      row("circle3", m.name, c.name, c.points.cols(), e, fit.summary, judge(c, e, fit), t);
    }
  }
  const std::vector<AxisMethod> axis = make_axis_methods(methods.plane, circle3);
  for (const AdversarialAxisCase& c : axis_corpus(options)) {
    const AxisInput input{.distal = &c.distal,
                          .proximal = c.proximal ? &*c.proximal : nullptr,
                          .reference = c.reference};
    for (const AxisMethod& m : axis) {
      const Expectation e = expectation_for(c, m);
      const auto t0 = Clock::now();
      const AxisFit fit = m.fit(input);
      const double t = seconds(t0);
      row("axis", m.name, c.name, c.distal.positions.cols(), e, fit.summary, judge(c, e, fit), t);
    }
  }
  return rows;
}

namespace {

// Points of the large case: 10⁵ in the default run and 10⁴ for --quick, so that the whole table
// takes seconds (10⁶, asserted by tests/experiments/test_adversarial.cpp, takes ~30 s here).
constexpr int kLargePoints = 100'000;
constexpr int kQuickLargePoints = 10'000;

void run(const RunConfig& cfg, const MethodSet& methods, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  if (cfg.rank != 0) return;
  const CorpusOptions options{.large_points = cfg.quick ? kQuickLargePoints : kLargePoints,
                              .only = {}};
  const std::vector<AdversarialRow> rows = run_adversarial(methods, options);
  CsvTable t({"family",       "method",     "case",           "points",       "expected",
              "why",          "status",     "output_written", "finite",       "checked",
              "correct",      "pass",       "center_error",   "radius_error", "normal_error_rad",
              "rms_distance", "iterations", "wall_time_s",    "reason",       "message"});
  int failures = 0;
  for (const AdversarialRow& r : rows) {
    failures += r.verdict.pass ? 0 : 1;
    t.add(r.family).add(r.method).add(r.case_name).add(static_cast<long long>(r.points));
    t.add(to_string(r.expectation.outcome)).add(r.expectation.why);
    t.add(to_string(r.summary.status)).add(r.summary.output_written ? 1 : 0);
    t.add(r.verdict.finite ? 1 : 0)
        .add(r.verdict.checked ? 1 : 0)
        .add(r.verdict.correct ? 1 : 0)
        .add(r.verdict.pass ? 1 : 0);
    t.add(r.verdict.center_error).add(r.verdict.radius_error).add(r.verdict.normal_error);
    t.add(r.verdict.rms_distance).add(r.summary.iterations).add(r.wall_time_s);
    t.add(r.verdict.reason).add(r.summary.message);
    t.end_row();
  }
  write_file_atomic(dir / "adversarial.csv", t.text());
  write_manifest(dir, "adversarial", "new: adversarial corpus", cfg, 0,
                 {{"options",
                   {{"large_points", options.large_points},
                    {"circle3_plane_method", "svd"},
                    {"rows", rows.size()},
                    {"failures", failures}}}},
                 {"adversarial.csv"},
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

Experiment adversarial_experiment() {
  return {"adversarial",
          "new: adversarial corpus",
          "every 2D, plane and 3D circle method on empty, non-finite, coincident, collinear, "
          "extreme and tiny-arc inputs: status, correctness and time per fit",
          0,
          0,
          &run};
}

}  // namespace arcid::exp
