// A user-defined method next to the built-in ones: the circumcircle of the first, middle and
// last points. It joins the built-in list as one more descriptor (here a closure with state, as
// a descriptor's `fit` may be), and that list reaches an experiment and the benchmarks as a
// MethodSet: `fitter-comparison --quick` and the method's benchmarks run on it. Its option
// `middle` is settable by name like a built-in method's (docs/conventions.md §5.3).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "arcid/bench/benchmarks.hpp"
#include "arcid/experiments/experiment.hpp"
#include "arcid/fitters/registry.hpp"

namespace {

// The method's minimum, in one place: its own check and its descriptor both read it.
constexpr int kThreePointMinPoints = 3;

struct ThreePointOptions {
  int middle = -1;  // index of the second point, strictly between the first and the last; -1: n/2

  template <typename Visit>
  void fields(Visit&& visit) {
    visit("middle", middle);
  }
};

arcid::Circle2Fit fit_three_point(arcid::Points2 p, const ThreePointOptions& options) {
  arcid::Circle2Fit out;
  if (p.cols() < kThreePointMinPoints) {
    out.summary = arcid::fit_failure(arcid::FitStatus::too_few_points, "needs 3 points");
    return out;
  }
  const Eigen::Index middle = options.middle < 0 ? p.cols() / 2 : options.middle;
  if (middle == 0 || middle >= p.cols() - 1) {
    out.summary = arcid::fit_failure(arcid::FitStatus::invalid_options,
                                     "middle must lie strictly between the first and last points");
    return out;
  }
  const Eigen::Vector2d a = p.col(0), b = p.col(middle), c = p.col(p.cols() - 1);
  const double d =
      2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  const Eigen::Vector2d center(
      (a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) +
       c.squaredNorm() * (a.y() - b.y())) /
          d,
      (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) +
       c.squaredNorm() * (b.x() - a.x())) /
          d);
  out.circle = {center, (a - center).norm()};
  out.summary = arcid::fit_success("circumcircle", 0, 0.0);
  return out;
}

// fitter-comparison --quick with `methods` into a scratch folder: true when its summary lists
// the user's method next to the built-in ones.
bool run_fitter_comparison(const arcid::MethodSet& methods) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "arcid_consumer_fitter_comparison";
  arcid::exp::RunConfig cfg;
  cfg.quick = true;
  cfg.progress = false;
  cfg.out = dir;
  arcid::exp::find_experiment("fitter-comparison")->run(cfg, methods, dir);
  std::ifstream in(dir / "summary.csv");
  std::stringstream summary;
  summary << in.rdbuf();
  std::filesystem::remove_all(dir);
  const bool listed = summary.str().find(",three-point,") != std::string::npos &&
                      summary.str().find(",hyper,") != std::string::npos;
  std::cout << "fitter-comparison --quick: three-point " << (listed ? "compared" : "MISSING")
            << '\n';
  return listed;
}

}  // namespace

int main() {
  std::vector<arcid::Circle2Method> methods(arcid::circle2_methods().begin(),
                                            arcid::circle2_methods().end());
  int calls = 0;  // state of the closure: how often the method ran
  const auto bind = [&calls](const ThreePointOptions& options) -> arcid::Circle2FitFn {
    return [&calls, options](arcid::Points2 p) {
      ++calls;
      return fit_three_point(p, options);
    };
  };
  methods.push_back({"three-point", arcid::MethodFamily::algebraic, kThreePointMinPoints,
                     "user example", bind({}), arcid::Invariance{}, false,
                     arcid::options_by_name<arcid::Circle2FitFn>(ThreePointOptions{}, bind)});
  Eigen::Matrix2Xd p(2, 9);
  for (int i = 0; i < 9; ++i) {
    const double t = 0.2 + 0.3 * i;
    p.col(i) = Eigen::Vector2d(1.0 + 2.0 * std::cos(t), -3.0 + 2.0 * std::sin(t));
  }
  bool ok = true;
  for (const auto& m : methods) {
    const arcid::Circle2Fit fit = m.fit(p);
    const double err =
        (fit.circle.center - Eigen::Vector2d(1.0, -3.0)).norm() + std::abs(fit.circle.radius - 2.0);
    std::cout << m.name << ": " << arcid::to_string(fit.summary.status) << " error " << err << '\n';
    ok = ok && fit.summary.ok() && err < 1e-9;
  }
  ok = ok && calls == 1;
  // Options by name reach the user's method as they reach the built-ins.
  const std::vector<arcid::NamedOption> middle{{"middle", std::int64_t{2}}};
  const auto configured = arcid::fit_with_options(methods.back(), middle);
  const bool by_name = !configured.error && configured.fit(p).summary.ok() && calls == 2 &&
                       configured.fields.size() == 1 && configured.fields[0].name == "middle";
  const std::vector<arcid::NamedOption> typo{{"midle", std::int64_t{2}}};
  const auto refused = arcid::fit_with_options(methods.back(), typo);
  const bool refuses =
      refused.error.has_value() &&
      refused.error->message == "method 'three-point': no option 'midle' (its options: middle)";
  std::cout << "options by name: " << (by_name && refuses ? "set and checked" : "BROKEN") << '\n';
  ok = ok && by_name && refuses;
  const arcid::MethodSet set{methods};
  ok = run_fitter_comparison(set) && ok;
  // Its benchmark, from the same suites as arcid-bench (one size, a short run).
  char arg0[] = "arcid_consumer";
  char filter[] = "--benchmark_filter=^circle2/three-point/arc60/20$";
  char min_time[] = "--benchmark_min_time=0.01";
  char* argv[] = {arg0, filter, min_time};
  ok = arcid::bench::run_benchmarks(3, argv, set) == 0 && ok;
  std::cout << (ok ? "consumer: ok" : "consumer: FAILED") << '\n';
  return ok ? 0 : 1;
}
