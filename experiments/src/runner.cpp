#include "arcid/experiments/runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/output.hpp"
#include "arcid/experiments/progress.hpp"
#include "arcid/experiments/version.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace arcid::exp {
namespace {

// Progress line on stderr (progress.hpp), drawn by its own thread so workers only bump a
// counter. `resumed` of the `total` units were done by an earlier run.
class Progress {
 public:
  Progress(std::string label, std::int64_t total, std::int64_t resumed, bool enabled)
      : label_(std::move(label)),
        eta_(total, resumed),
        done_(resumed),
        enabled_(enabled && ::isatty(STDERR_FILENO)) {
    if (enabled_) thread_ = std::thread([this] { loop(); });
  }
  ~Progress() {
    if (!enabled_) return;
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_one();
    thread_.join();
    draw();
    std::fputc('\n', stderr);
  }
  void tick() { done_.fetch_add(1, std::memory_order_relaxed); }

 private:
  void loop() {
    std::unique_lock lock(mutex_);
    while (!cv_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; })) draw();
  }
  void draw() {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    eta_.update(elapsed, done_.load(std::memory_order_relaxed));
    const std::string line =
        progress_line(label_, eta_.fraction(), eta_.seconds_left(), terminal_columns());
    std::fprintf(stderr, "\r%s\033[K", line.c_str());  // clear what a longer line left
    std::fflush(stderr);
  }
  std::string label_;
  EtaEstimator eta_;
  std::atomic<std::int64_t> done_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

void stats_columns(std::vector<std::string>& header, const std::string& metric) {
  for (const char* s : {"median_", "se_median_", "mean_", "se_mean_", "rmse_", "p90_"}) {
    header.push_back(s + metric);
  }
}

void add_stats(CsvTable& t, const SampleStats& s) {
  t.add(s.median).add(s.se_median).add(s.mean).add(s.se_mean).add(s.rms).add(s.p90);
}

}  // namespace

int resolve_threads(const RunConfig& cfg) {
  if (cfg.threads > 0) return cfg.threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

std::uint64_t scenario_id(std::string_view name) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void on_sigint(int) { g_stop_requested.store(true); }

// What identifies a run: units written by a different study, seed, trial count or method list
// are never reused. Saved next to the units, so a resume can say what differs.
nlohmann::ordered_json run_identity(const Study& study, std::int64_t trials, const RunConfig& cfg) {
  std::vector<std::string> scenarios;
  for (const auto& s : study.scenarios) scenarios.push_back(s.name);
  return {
      {"experiment", study.experiment},      {"trials", trials},       {"seed", cfg.seed},
      {"unit_size", cfg.unit_size},          {"scenarios", scenarios}, {"methods", study.methods},
      {"extra_metrics", study.extra_metrics}};
}

// Refuses to resume into units of another run, naming each setting that differs. Without a saved
// identity there is nothing to compare; each unit's fingerprint still guards it.
void check_resumable(const std::filesystem::path& units, const nlohmann::ordered_json& identity) {
  std::ifstream in(units / "run.json");
  if (!in) return;
  const auto saved = nlohmann::ordered_json::parse(in, nullptr, false);
  std::string differences;
  for (const auto& [key, value] : identity.items()) {
    const bool same = saved.is_object() && saved.contains(key) && saved[key] == value;
    if (same) continue;
    differences += (differences.empty() ? "" : "; ") + key + " " +
                   (saved.is_object() && saved.contains(key) ? saved[key].dump() : "unknown") +
                   " there, " + value.dump() + " here";
  }
  if (!differences.empty()) {
    throw std::invalid_argument("--resume: the work units in " + units.string() +
                                " belong to another run (" + differences +
                                "); resume with the original arguments, or run without --resume "
                                "to start over");
  }
}

// Unit file: magic, fingerprint, record count, then the records field by field. Written and read
// on the same kind of machine (native byte order), as a run's scratch state.
constexpr char kUnitMagic[8] = {'A', 'R', 'C', 'I', 'D', 'U', '2', '\n'};

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
bool get(const std::string& in, std::size_t& pos, T& v) {
  if (pos + sizeof v > in.size()) return false;
  std::memcpy(&v, in.data() + pos, sizeof v);
  pos += sizeof v;
  return true;
}

std::string encode_unit(std::uint64_t fingerprint, std::span<const TrialRecord> records) {
  std::string out(kUnitMagic, sizeof kUnitMagic);
  put(out, fingerprint);
  put(out, static_cast<std::uint64_t>(records.size()));
  for (const TrialRecord& r : records) {
    put(out, r.scenario);
    put(out, r.method);
    put(out, r.trial);
    put(out, static_cast<int>(r.status));
    put(out, r.iterations);
    put(out, static_cast<int>(r.failed));
    for (const double v :
         {r.center_error, r.radius_error, r.q, r.axis_angle_deg, r.axis_distance}) {
      put(out, v);
    }
    put(out, static_cast<std::uint64_t>(r.extra.size()));
    for (const double v : r.kcr_ratio) put(out, v);
    for (const double v : r.extra) put(out, v);
  }
  return out;
}

bool decode_unit(const std::string& in, std::uint64_t fingerprint, std::span<TrialRecord> records) {
  if (in.size() < sizeof kUnitMagic ||
      in.compare(0, sizeof kUnitMagic, kUnitMagic, sizeof kUnitMagic) != 0) {
    return false;
  }
  std::size_t pos = sizeof kUnitMagic;
  std::uint64_t fp = 0, count = 0;
  if (!get(in, pos, fp) || fp != fingerprint || !get(in, pos, count) || count != records.size()) {
    return false;
  }
  for (TrialRecord& r : records) {
    int status = 0, failed = 0;
    std::uint64_t n_extra = 0;
    if (!get(in, pos, r.scenario) || !get(in, pos, r.method) || !get(in, pos, r.trial) ||
        !get(in, pos, status) || !get(in, pos, r.iterations) || !get(in, pos, failed) ||
        !get(in, pos, r.center_error) || !get(in, pos, r.radius_error) || !get(in, pos, r.q) ||
        !get(in, pos, r.axis_angle_deg) || !get(in, pos, r.axis_distance) ||
        !get(in, pos, n_extra) || n_extra > 1024) {
      return false;
    }
    r.status = static_cast<FitStatus>(status);
    r.failed = failed != 0;
    for (double& v : r.kcr_ratio) {
      if (!get(in, pos, v)) return false;
    }
    r.extra.resize(n_extra);
    for (double& v : r.extra) {
      if (!get(in, pos, v)) return false;
    }
  }
  return pos == in.size();
}

std::filesystem::path unit_path(const RunConfig& cfg, std::int64_t unit) {
  return cfg.out / ".units" / ("unit-" + std::to_string(unit) + ".bin");
}

bool load_unit(const std::filesystem::path& path, std::uint64_t fingerprint,
               std::span<TrialRecord> records) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_unit(bytes, fingerprint, records);
}

}  // namespace

void request_stop() { g_stop_requested.store(true); }
void clear_stop_request() { g_stop_requested.store(false); }

void install_stop_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
}

std::vector<TrialRecord> run_trials(const Study& study, std::int64_t trials, const RunConfig& cfg,
                                    const TrialFunction& fn) {
  if (study.q_dof() > kMaxKcrParameters) {
    throw std::invalid_argument("a study's KCR bound has at most " +
                                std::to_string(kMaxKcrParameters) + " parameters");
  }
  const auto n_methods = static_cast<std::int64_t>(study.methods.size());
  const auto n_scenarios = static_cast<std::int64_t>(study.scenarios.size());
  const std::int64_t unit_size = std::max(1, cfg.unit_size);
  const std::int64_t units_per_scenario = (trials + unit_size - 1) / unit_size;
  const std::int64_t n_units = n_scenarios * units_per_scenario;
  const nlohmann::ordered_json identity = run_identity(study, trials, cfg);
  const std::uint64_t fingerprint = scenario_id(identity.dump());
  std::vector<TrialRecord> records(static_cast<std::size_t>(n_scenarios * trials * n_methods));
  const auto unit_records = [&](std::int64_t unit) {
    const std::int64_t scenario = unit / units_per_scenario;
    const std::int64_t first = (unit % units_per_scenario) * unit_size;
    const std::int64_t count = std::min(unit_size, trials - first);
    return std::span<TrialRecord>(records.data() + (scenario * trials + first) * n_methods,
                                  static_cast<std::size_t>(count * n_methods));
  };
  if (cfg.checkpoint && cfg.resume) check_resumable(cfg.out / ".units", identity);
  if (cfg.checkpoint && !cfg.resume && cfg.rank == 0) {
    std::filesystem::remove_all(cfg.out / ".units");
  }
  if (cfg.ranks > 1) cfg.barrier();
  if (cfg.checkpoint) {
    std::filesystem::create_directories(cfg.out / ".units");
    if (cfg.rank == 0) write_file_atomic(cfg.out / ".units" / "run.json", identity.dump(2) + "\n");
  }
  // Units this process computes: its share, less those already saved by an earlier run.
  std::vector<std::int64_t> todo;
  std::int64_t share = 0;
  for (std::int64_t u = cfg.rank; u < n_units; u += cfg.ranks) {
    ++share;
    if (cfg.resume && load_unit(unit_path(cfg, u), fingerprint, unit_records(u))) continue;
    todo.push_back(u);
  }
  if (cfg.resume && cfg.progress && cfg.ranks == 1) {
    const auto reused = n_units - static_cast<std::int64_t>(todo.size());
    std::fprintf(stderr, "arcid: resuming %s: %lld of %lld work units reused\n",
                 cfg.out.string().c_str(), static_cast<long long>(reused),
                 static_cast<long long>(n_units));
  }
  Progress progress(study.experiment, share, share - static_cast<std::int64_t>(todo.size()),
                    cfg.progress && cfg.rank == 0);
  const int threads = resolve_threads(cfg);
  std::atomic<bool> stopped{false};
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t k = 0; k < todo.size(); ++k) {
    if (g_stop_requested.load()) {
      stopped.store(true);
      continue;
    }
    const std::int64_t unit = todo[k];
    const int scenario = static_cast<int>(unit / units_per_scenario);
    const std::int64_t first = (unit % units_per_scenario) * unit_size;
    const std::span<TrialRecord> out = unit_records(unit);
    for (std::int64_t t = 0; t < static_cast<std::int64_t>(out.size()) / n_methods; ++t) {
      const std::span<TrialRecord> slots =
          out.subspan(static_cast<std::size_t>(t * n_methods), static_cast<std::size_t>(n_methods));
      for (std::int64_t m = 0; m < n_methods; ++m) {
        slots[static_cast<std::size_t>(m)].scenario = scenario;
        slots[static_cast<std::size_t>(m)].method = static_cast<int>(m);
        slots[static_cast<std::size_t>(m)].trial = first + t;
      }
      fn(scenario, first + t, slots);
    }
    if (cfg.checkpoint) write_file_atomic(unit_path(cfg, unit), encode_unit(fingerprint, out));
    progress.tick();
  }
  if (stopped.load()) {
    throw RunInterrupted("interrupted: finished work units are saved in " +
                         (cfg.out / ".units").string() +
                         "; run the same command with --resume to finish");
  }
  if (cfg.ranks > 1) {
    // Every rank's units are on disk once all ranks pass the barrier; rank 0 reads the others'
    // back (the other ranks are done: only rank 0 writes outputs).
    cfg.barrier();
    if (cfg.rank != 0) return records;
    for (std::int64_t u = 0; u < n_units; ++u) {
      if (u % cfg.ranks == 0) continue;
      if (!load_unit(unit_path(cfg, u), fingerprint, unit_records(u))) {
        throw std::runtime_error("work unit " + std::to_string(u) + " missing or corrupt in " +
                                 (cfg.out / ".units").string());
      }
    }
  }
  return records;
}

void write_manifest(const std::filesystem::path& dir, const ManifestHeader& header,
                    const nlohmann::ordered_json& details, const std::vector<std::string>& files,
                    double wall_seconds) {
  nlohmann::ordered_json manifest;
  manifest["experiment"] = header.experiment;
  // The experiment's place in the registry: the report shows sections in this order. Outputs
  // that are not registered experiments (the benchmarks) have none.
  if (const Experiment* e = find_experiment(header.experiment)) {
    manifest["position"] = e - experiments().data();
  }
  manifest["reproduces"] = header.reproduces;
  manifest["git_revision"] = git_revision();
  manifest["build_type"] = build_type();
  manifest["seed"] = header.seed;
  manifest["trials"] = header.trials;
  manifest["threads"] = header.threads;
  manifest["ranks"] = header.ranks;
  manifest["unit_size"] = header.unit_size;
  manifest["quick"] = header.quick;
  for (const auto& [key, value] : details.items()) manifest[key] = value;
  manifest["wall_time_s"] = wall_seconds;
  manifest["files"] = files;
  write_file_atomic(dir / "manifest.json", manifest.dump(2) + "\n");
}

void write_manifest(const std::filesystem::path& dir, const std::string& experiment,
                    const std::string& reproduces, const RunConfig& cfg, std::int64_t trials,
                    const nlohmann::ordered_json& details, const std::vector<std::string>& files,
                    double wall_seconds) {
  write_manifest(dir,
                 ManifestHeader{experiment, reproduces, cfg.seed, trials, resolve_threads(cfg),
                                cfg.ranks, cfg.unit_size, cfg.quick},
                 details, files, wall_seconds);
}

namespace {

// The statistics block of summary.csv, written twice: over all trials (failures as infinite
// errors; the plain column names) and over the converged trials (suffix "_converged").
void block_header(std::vector<std::string>& header, const Study& study, const std::string& suffix) {
  std::vector<std::string> h{
      "median_center_error", "se_median_center_error", "p90_center_error", "rmse_center",
      "median_radius_error", "se_median_radius_error", "p90_radius_error", "bias_radius",
      "se_bias_radius",      "median_bias_radius",     "q_mean_ratio",     "se_q_mean_ratio",
      "q_median_ratio",      "se_q_median_ratio"};
  for (const std::string& p : study.kcr_parameters) {
    h.push_back("mse_kcr_" + p);
    h.push_back("se_mse_kcr_" + p);
  }
  if (study.axis_metrics) {
    stats_columns(h, "axis_angle_deg");
    stats_columns(h, "axis_distance");
  }
  for (const auto& e : study.extra_metrics) stats_columns(h, e);
  for (auto& name : h) header.push_back(name + suffix);
}

void block_values(CsvTable& t, const Study& study, const SummaryRow& r, bool converged) {
  const auto pick = [converged](const MetricSummary& m) -> const SampleStats& {
    return converged ? m.converged : m.all;
  };
  const double q_median = chi_squared_median(study.q_dof());
  const SampleStats& center = pick(r.center_error);
  const SampleStats& abs_radius = pick(r.abs_radius_error);
  const SampleStats& radius = pick(r.radius_error);
  const SampleStats& q = pick(r.q);
  t.add(center.median).add(center.se_median).add(center.p90).add(center.rms);
  t.add(abs_radius.median).add(abs_radius.se_median).add(abs_radius.p90);
  t.add(radius.mean).add(radius.se_mean).add(radius.median);
  t.add(q.mean / study.q_dof()).add(q.se_mean / study.q_dof());
  t.add(q.median / q_median).add(q.se_median / q_median);
  for (std::size_t k = 0; k < study.kcr_parameters.size(); ++k) {
    t.add(pick(r.kcr_ratio[k]).mean).add(pick(r.kcr_ratio[k]).se_mean);
  }
  if (study.axis_metrics) {
    add_stats(t, pick(r.axis_angle_deg));
    add_stats(t, pick(r.axis_distance));
  }
  for (const auto& e : r.extra) add_stats(t, pick(e));
}

}  // namespace

std::string summary_csv(const Study& study, const std::vector<SummaryRow>& rows) {
  std::vector<std::string> header{"scenario", "method", "n_points", "sigma"};
  std::vector<std::string> param_names;
  if (!study.scenarios.empty()) {
    for (const auto& [name, value] : study.scenarios.front().parameters) {
      header.push_back(name);
      param_names.push_back(name);
    }
  }
  for (const char* h :
       {"trials", "failures", "failure_rate", "se_failure_rate", "mean_iterations", "q_dof"}) {
    header.emplace_back(h);
  }
  block_header(header, study, "");
  block_header(header, study, "_converged");
  // A scenario parameter named like a fixed column would make a reader keyed by name pick
  // either copy; that is a bug in the experiment's scenario list.
  std::vector<std::string> sorted = header;
  std::sort(sorted.begin(), sorted.end());
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end()) {
    throw std::logic_error("summary.csv of " + study.experiment + " would have two columns named " +
                           *twice);
  }
  CsvTable t(header);
  for (const SummaryRow& r : rows) {
    const Scenario& s = study.scenarios[static_cast<std::size_t>(r.scenario)];
    t.add(s.name)
        .add(study.methods[static_cast<std::size_t>(r.method)])
        .add(s.n_points)
        .add(s.sigma);
    for (std::size_t k = 0; k < param_names.size(); ++k) t.add(s.parameters[k].second);
    t.add(r.trials).add(r.failures).add(static_cast<double>(r.failures) / r.trials);
    t.add(failure_rate_se(r.failures, r.trials)).add(r.mean_iterations).add(study.q_dof());
    block_values(t, study, r, false);
    block_values(t, study, r, true);
    t.end_row();
  }
  return t.text();
}

void write_study(const Study& study, const std::vector<TrialRecord>& records, std::int64_t trials,
                 const RunConfig& cfg, const std::filesystem::path& dir, double wall_seconds) {
  if (cfg.rank != 0) return;
  std::vector<std::string> header{"scenario",   "method",       "trial",        "status", "failed",
                                  "iterations", "center_error", "radius_error", "q"};
  if (study.axis_metrics) {
    header.emplace_back("axis_angle_deg");
    header.emplace_back("axis_distance");
  }
  for (const auto& e : study.extra_metrics) header.push_back(e);
  CsvTable t(header);
  for (const TrialRecord& r : records) {
    t.add(study.scenarios[static_cast<std::size_t>(r.scenario)].name)
        .add(study.methods[static_cast<std::size_t>(r.method)])
        .add(static_cast<long long>(r.trial))
        .add(to_string(r.status))
        .add(r.failed ? 1 : 0)
        .add(r.iterations)
        .add(r.center_error)
        .add(r.radius_error)
        .add(r.q);
    if (study.axis_metrics) t.add(r.axis_angle_deg).add(r.axis_distance);
    for (std::size_t k = 0; k < study.extra_metrics.size(); ++k) {
      t.add(k < r.extra.size() ? r.extra[k] : TrialRecord::kNaNd);
    }
    t.end_row();
  }
  const auto rows = summarize(records, static_cast<int>(study.scenarios.size()),
                              static_cast<int>(study.methods.size()), study.extra_metrics.size());
  write_file_atomic(dir / "trials.csv", t.text());
  write_file_atomic(dir / "summary.csv", summary_csv(study, rows));
  write_manifest(dir, study.experiment, study.reproduces, cfg, trials,
                 {{"scenarios", study.scenarios.size()},
                  {"methods", study.methods},
                  {"q_dof", study.q_dof()},
                  {"options", study.options}},
                 {"trials.csv", "summary.csv"}, wall_seconds);
  std::filesystem::remove_all(cfg.out / ".units");
}

}  // namespace arcid::exp
