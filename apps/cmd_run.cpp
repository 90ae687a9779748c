#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/reports/report.hpp"
#include "commands.hpp"
#include "method_args.hpp"
#include "option_checks.hpp"
#include "process_group.hpp"

namespace arcid::cli {
namespace {

std::ostream& null_stream() {
  static std::ostream sink(nullptr);
  return sink;
}

struct RunArgs {
  std::string name;
  bool list = false;
  std::int64_t trials = 0;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out;
  bool quick = false;
  bool resume = false;
  std::string grid = "default";
  std::vector<std::string> methods;  // empty: every registered method
};

// The 2D methods to compare: the whole registry, or the --methods subset in registry order.
MethodSet method_set(const RunArgs& a) {
  static std::vector<Circle2Method> chosen;
  if (a.methods.empty()) return {};
  chosen.clear();
  for (const auto& name : a.methods) {
    chosen.push_back(circle2_method_arg(name, "in --methods"));
  }
  return MethodSet{chosen};
}

exp::RunConfig to_config(const RunArgs& a, const std::string& out) {
  exp::RunConfig cfg;
  cfg.trials = a.trials;
  cfg.seed = a.seed;
  cfg.threads = a.threads;
  cfg.out = out;
  cfg.quick = a.quick;
  cfg.full_grid = a.grid == "full";
  cfg.resume = a.resume;
  cfg.checkpoint = true;
  cfg.rank = process_group().rank;
  cfg.ranks = process_group().size;
  cfg.barrier = process_group().barrier;
  cfg.progress = cfg.rank == 0;
  return cfg;
}

void run_one(const exp::Experiment& e, const exp::RunConfig& cfg, const MethodSet& methods,
             const std::string& dir) {
  const auto start = std::chrono::steady_clock::now();
  // Only rank 0 speaks; other ranks of an MPI job work silently.
  std::ostream& log = cfg.rank == 0 ? std::cerr : null_stream();
  log << "arcid: running " << e.name << " (" << exp::trials_for(e, cfg) << " trials per cell, seed "
      << cfg.seed << ", " << exp::resolve_threads(cfg) << " threads"
      << (cfg.ranks > 1 ? " x " + std::to_string(cfg.ranks) + " ranks" : "") << ") -> " << dir
      << '\n';
  exp::install_stop_handler();
  e.run(cfg, methods, dir);
  log << "arcid: " << e.name << " done in " << std::fixed << std::setprecision(1)
      << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
}

void print_experiments(std::ostream& os) {
  std::size_t width = 0;
  for (const auto& e : exp::experiments()) width = std::max(width, e.name.size());
  for (const auto& e : exp::experiments()) {
    os << std::left << std::setw(static_cast<int>(width + 2)) << e.name << e.reproduces << '\n';
  }
}

void add_common(CLI::App* cmd, RunArgs& a) {
  // 1e9 trials per cell is hours of CPU for the fastest experiment: beyond it is a typo.
  cmd->add_option("--trials", a.trials, "Trials per scenario (default: the experiment's)")
      ->check(integer_in<std::int64_t>(1, 1'000'000'000));
  cmd->add_option("--seed", a.seed, "Master seed")
      ->capture_default_str()
      ->check(integer_in<std::uint64_t>(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--threads", a.threads, "Threads (default: all cores)")
      ->check(integer_in(1, 1024));
  cmd->add_option("--methods", a.methods, "Only these 2D methods (comma-separated)")
      ->delimiter(',');
  cmd->add_flag("--resume", a.resume,
                "Finish an interrupted run in the same --out (same arguments otherwise)");
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  static RunArgs a;
  a.out = "out/run";
  auto* cmd = app.add_subcommand("run", "Run one experiment (see --list)");
  cmd->add_option("name", a.name, "Experiment name");
  cmd->add_flag("--list", a.list, "List the experiments");
  add_common(cmd, a);
  cmd->add_option("--out", a.out, "Output directory")->capture_default_str()->check(non_empty());
  cmd->add_flag("--quick", a.quick, "Smoke-test size");
  cmd->add_option("--grid", a.grid,
                  "Cells: the experiment's default grid, or every cell of its full grid "
                  "(axis-methods; for sweeps and MPI)")
      ->check(CLI::IsMember({"default", "full"}))
      ->capture_default_str();
  cmd->callback([&exit_code] {
    if (a.list || a.name.empty()) {
      // Without a name it is a usage error: the list goes to stderr, stdout stays empty.
      if (!a.list) std::cerr << "arcid run: name an experiment:\n";
      print_experiments(a.list ? std::cout : std::cerr);
      exit_code = a.list ? 0 : 2;
      return;
    }
    const exp::Experiment* e = exp::find_experiment(a.name);
    if (e == nullptr) {
      throw std::invalid_argument("unknown experiment '" + a.name + "' (see `arcid run --list`)");
    }
    try {
      run_one(*e, to_config(a, a.out), method_set(a), a.out);
      exit_code = 0;
    } catch (const exp::RunInterrupted& stop) {
      std::cerr << "arcid: " << stop.what() << '\n';
      exit_code = 130;
    }
  });
}

void add_reproduce_command(CLI::App& app, int& exit_code) {
  static RunArgs a;
  a.out = "out";
  auto* cmd = app.add_subcommand("reproduce", "Run every experiment, then write the report");
  add_common(cmd, a);
  cmd->add_option("--out", a.out, "Output directory")->capture_default_str()->check(non_empty());
  cmd->add_flag("--quick", a.quick, "Small trial counts (about a minute; CI smoke test)");
  cmd->callback([&exit_code] {
    const auto start = std::chrono::steady_clock::now();
    for (const auto& e : exp::experiments()) {
      const std::string dir = a.out + "/" + std::string(e.name);
      try {
        run_one(e, to_config(a, dir), method_set(a), dir);
      } catch (const exp::RunInterrupted& stop) {
        std::cerr << "arcid: " << e.name << ": " << stop.what() << '\n';
        exit_code = 130;
        return;
      }
    }
    if (process_group().rank != 0) return;
    const auto report = reports::write_report(a.out, a.out + "/report");
    std::cerr << "arcid: reproduce finished in " << std::fixed << std::setprecision(1)
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
              << " s\n";
    std::cout << "report: " << report.html.string() << "\n        " << report.markdown.string()
              << '\n';
    exit_code = 0;
  });
}

void add_report_command(CLI::App& app, int& exit_code) {
  static std::string in = "out";
  static std::string out;
  auto* cmd = app.add_subcommand("report", "Render the report from experiment outputs");
  cmd->add_option("--in", in, "Directory holding one folder per experiment")
      ->capture_default_str()
      ->check(non_empty());
  cmd->add_option("--out", out, "Report directory (default: IN/report)")->check(non_empty());
  cmd->callback([&exit_code] {
    const auto report = reports::write_report(in, out.empty() ? in + "/report" : out);
    std::cout << "report: " << report.html.string() << "\n        " << report.markdown.string()
              << '\n';
    exit_code = 0;
  });
}

}  // namespace arcid::cli
