// The Monte Carlo runner: scenario × methods × trials, parallel with OpenMP.
//
// Determinism: every (scenario, trial) draws from its own random stream (the experiment derives
// it from master seed, scenario and trial index), writes only its own pre-allocated record slots,
// and aggregation runs after the parallel loop in a fixed order. So results are bit-identical for
// any thread count and scheduling.
//
// Work units: the trials of each scenario are cut into blocks of `unit_size` trials (a fixed
// size, independent of threads and ranks). With checkpointing on, each finished unit is written
// atomically to <out>/.units/; `resume` reuses every valid unit file found there, so a killed run
// finishes with no trial lost or counted twice and the final files are byte-identical to an
// uninterrupted run. The same files let several processes (MPI ranks) share a run: rank r
// computes the units u with u mod size = r, and after a barrier every rank can read all units.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arcid/experiments/records.hpp"

namespace arcid::exp {

struct RunConfig {
  std::int64_t trials = 0;  // per scenario; 0 = the experiment's default
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = all cores
  std::filesystem::path out = "out";
  bool quick = false;       // the experiment's smoke-test size (arcid reproduce --quick)
  bool full_grid = false;   // sweeps: every cell of the experiment's full grid, not its default
  bool progress = true;     // progress bar on stderr when it is a terminal
  bool checkpoint = false;  // write finished work units to <out>/.units/
  bool resume = false;      // reuse valid unit files from an earlier, interrupted run
  int unit_size = 50;       // trials per work unit
  // Sharing one run between processes (set by the MPI front end; defaults: one process).
  int rank = 0;
  int ranks = 1;
  void (*barrier)() = nullptr;  // waits for every rank; required when ranks > 1
};

// Thrown by run_trials when a stop was requested (SIGINT): finished units are saved.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs a SIGINT handler that asks running studies to stop at the next unit boundary.
void install_stop_handler();
// What the handler does, and its reset (for a process that runs again after a stop, e.g. tests).
void request_stop();
void clear_stop_request();

// What a study measured: its cells and how to label them.
struct Study {
  std::string experiment;
  std::vector<Scenario> scenarios;
  std::vector<std::string> methods;
  std::vector<std::string> extra_metrics;
  // The parameters of the KCR bound, in the order of its error vector: (a, b, R) for a circle
  // in the plane, kcr_circle3's frame components for a circle in space. q has one degree of
  // freedom per parameter; summary.csv gets an mse_kcr_<name> column for each.
  std::vector<std::string> kcr_parameters{"a", "b", "R"};
  [[nodiscard]] int q_dof() const { return static_cast<int>(kcr_parameters.size()); }
  bool axis_metrics = false;  // write axis angle/distance columns
  nlohmann::ordered_json options = nlohmann::ordered_json::object();  // documented choices used
  std::string reproduces;  // the dissertation's table/figure, or "" for new studies
};

// Fills `out` (one record per method, pre-sized) for one trial of one scenario.
using TrialFunction =
    std::function<void(int scenario, std::int64_t trial, std::span<TrialRecord> out)>;

// Runs every scenario × trial; returns records in (scenario, trial, method) order. Rank 0 returns
// the complete set (read back from the unit files when ranks > 1); other ranks only their share.
std::vector<TrialRecord> run_trials(const Study& study, std::int64_t trials, const RunConfig& cfg,
                                    const TrialFunction& fn);

// Number of threads a config asks for (cfg.threads, or all cores when 0).
int resolve_threads(const RunConfig& cfg);

// Writes trials.csv, summary.csv and manifest.json into `dir` (each atomically; the manifest
// last, so its presence marks a complete run), then removes the run's unit files. Only rank 0
// writes; other ranks return at once.
void write_study(const Study& study, const std::vector<TrialRecord>& records, std::int64_t trials,
                 const RunConfig& cfg, const std::filesystem::path& dir, double wall_seconds);

// The manifest of any experiment run: provenance, configuration and the files written. Written
// last (atomically), so its presence marks a complete output folder.
void write_manifest(const std::filesystem::path& dir, const std::string& experiment,
                    const std::string& reproduces, const RunConfig& cfg, std::int64_t trials,
                    const nlohmann::ordered_json& details, const std::vector<std::string>& files,
                    double wall_seconds);

// The summary table of a study as CSV text (exposed for tests).
std::string summary_csv(const Study& study, const std::vector<SummaryRow>& rows);

// Stable 64-bit id of a scenario name (FNV-1a): adding or reordering scenarios does not change
// another scenario's random streams.
std::uint64_t scenario_id(std::string_view name);

}  // namespace arcid::exp
