#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <filesystem>

#include "arcid/experiments/output.hpp"
#include "arcid/experiments/runner.hpp"
#include "csv_rows.hpp"

namespace arcid::exp {
namespace {

namespace fs = std::filesystem;

// A synthetic study: each trial draws from its own stream and does a little floating-point work.
Study toy_study() {
  Study s;
  s.experiment = "toy";
  s.scenarios = {{"a", 10, 0.1, {{"arc_deg", 60}}}, {"b", 20, 0.2, {{"arc_deg", 90}}}};
  s.methods = {"m0", "m1", "m2"};
  s.extra_metrics = {"extra_metric"};
  return s;
}

std::vector<TrialRecord> run_toy(const Study& study, int threads) {
  RunConfig cfg;
  cfg.threads = threads;
  cfg.seed = 42;
  cfg.progress = false;
  return run_trials(
      study, 200, cfg, [&](int scenario, std::int64_t trial, std::span<TrialRecord> out) {
        boost::random::mt19937_64 engine(
            cfg.seed ^ (scenario_id(study.scenarios[scenario].name) +
                        static_cast<std::uint64_t>(trial) * 0x9E3779B97F4A7C15ULL));
        boost::random::normal_distribution<double> normal(0.0, study.scenarios[scenario].sigma);
        for (auto& r : out) {
          double acc = 0;
          for (int k = 0; k < 50; ++k) acc += std::sin(normal(engine));
          r.status = FitStatus::ok;
          r.failed = r.method == 2 && trial % 7 == 0;
          r.center_error = std::abs(acc);
          r.radius_error = acc;
          r.q = acc * acc;
          r.extra = {acc / 3};
        }
      });
}

TEST(Runner, ResultsAreIdenticalForAnyThreadCount) {
  const Study study = toy_study();
  const auto one = run_toy(study, 1);
  const auto two = run_toy(study, 2);
  const auto four = run_toy(study, 4);
  const auto rows1 = summarize(one, 2, 3, 1);
  EXPECT_EQ(summary_csv(study, rows1), summary_csv(study, summarize(two, 2, 3, 1)));
  EXPECT_EQ(summary_csv(study, rows1), summary_csv(study, summarize(four, 2, 3, 1)));
  ASSERT_EQ(one.size(), 2u * 200u * 3u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].center_error, four[i].center_error) << i;  // bitwise, not approximately
  }
}

TEST(Runner, StopAndResumeLoseNoTrialAndCountNoneTwice) {
  const Study study = toy_study();
  const fs::path dir = fs::temp_directory_path() / ("arcid_resume_" + std::to_string(::getpid()));
  RunConfig cfg;
  cfg.out = dir;
  cfg.threads = 2;
  cfg.seed = 42;
  cfg.progress = false;
  cfg.checkpoint = true;
  cfg.unit_size = 16;
  const auto reference = run_toy(study, 1);
  std::atomic<int> calls{0};
  bool interrupt = true;
  const auto fn = [&](int scenario, std::int64_t trial, std::span<TrialRecord> out) {
    if (++calls == 150 && interrupt) request_stop();  // a SIGINT in the middle of the run
    for (auto& r : out) {
      const auto& ref =
          reference[static_cast<std::size_t>((scenario * 200 + trial) * 3 + r.method)];
      r.status = ref.status;
      r.failed = ref.failed;
      r.center_error = ref.center_error;
      r.radius_error = ref.radius_error;
      r.q = ref.q;
      r.extra = ref.extra;
    }
  };
  EXPECT_THROW(run_trials(study, 200, cfg, fn), RunInterrupted);
  clear_stop_request();
  std::size_t saved = 0;
  for (const auto& e : fs::directory_iterator(dir / ".units")) {
    saved += e.path().extension() == ".bin" ? 1 : 0;
  }
  EXPECT_GT(saved, 0u);
  EXPECT_LT(saved, 2u * 13u);  // 200 trials / 16 per unit = 13 units per scenario
  calls = 0;
  interrupt = false;
  cfg.resume = true;
  const auto resumed = run_trials(study, 200, cfg, fn);
  EXPECT_LT(calls.load(), 2 * 200);  // the saved units were not recomputed
  EXPECT_EQ(summary_csv(study, summarize(resumed, 2, 3, 1)),
            summary_csv(study, summarize(reference, 2, 3, 1)));
  fs::remove_all(dir);
}

// What a resume with one setting changed is told (the message of std::invalid_argument).
std::string resume_refusal(const fs::path& dir, const Study& study, std::int64_t trials,
                           std::uint64_t seed) {
  RunConfig cfg;
  cfg.out = dir;
  cfg.seed = seed;
  cfg.progress = false;
  cfg.checkpoint = true;
  cfg.resume = true;
  try {
    run_trials(study, trials, cfg, [](int, std::int64_t, std::span<TrialRecord>) {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Runner, ResumeRefusesTheUnitsOfAnotherRun) {
  const Study study = toy_study();
  const fs::path dir = fs::temp_directory_path() / ("arcid_refuse_" + std::to_string(::getpid()));
  RunConfig cfg;
  cfg.out = dir;
  cfg.seed = 42;
  cfg.progress = false;
  cfg.checkpoint = true;
  int calls = 0;
  const auto interrupt_after_one_unit = [&](int, std::int64_t, std::span<TrialRecord> out) {
    if (++calls == cfg.unit_size) request_stop();
    for (auto& r : out) r.failed = true;
  };
  cfg.threads = 1;
  EXPECT_THROW(run_trials(study, 200, cfg, interrupt_after_one_unit), RunInterrupted);
  clear_stop_request();
  ASSERT_TRUE(fs::exists(dir / ".units" / "run.json"));
  EXPECT_NE(resume_refusal(dir, study, 200, 43).find("seed 42 there, 43 here"), std::string::npos);
  EXPECT_NE(resume_refusal(dir, study, 100, 42).find("trials 200 there, 100 here"),
            std::string::npos);
  Study fewer = study;
  fewer.methods.pop_back();
  const std::string methods = resume_refusal(dir, fewer, 200, 42);
  EXPECT_NE(methods.find("methods"), std::string::npos) << methods;
  EXPECT_EQ(methods.find("seed"), std::string::npos) << methods;  // only what differs is named
  Study renamed = study;
  renamed.scenarios[1].name = "c";
  EXPECT_NE(resume_refusal(dir, renamed, 200, 42).find("scenarios"), std::string::npos);
  // Without the saved identity (an older run), each unit's fingerprint still guards it: a resume
  // with another seed recomputes every unit instead of reusing the saved one.
  fs::remove(dir / ".units" / "run.json");
  RunConfig other = cfg;
  other.seed = 43;
  other.resume = true;
  calls = 0;
  run_trials(study, 200, other, [&](int, std::int64_t, std::span<TrialRecord> out) {
    ++calls;
    for (auto& r : out) r.failed = true;
  });
  EXPECT_EQ(calls, 2 * 200);
  // The refused resumes left the saved run alone: the same arguments still resume it.
  EXPECT_EQ(resume_refusal(dir, study, 200, 43), "");
  fs::remove_all(dir);
}

TEST(Runner, WritesTheDocumentedFiles) {
  const Study study = toy_study();
  const fs::path dir = fs::temp_directory_path() / ("arcid_runner_" + std::to_string(::getpid()));
  RunConfig cfg;
  cfg.progress = false;
  write_study(study, run_toy(study, 2), 200, cfg, dir, 0.5);
  const std::string summary = test::read_text_file(dir / "summary.csv");
  const std::string required =
      "scenario,method,n_points,sigma,arc_deg,trials,failures,failure_rate,";
  EXPECT_EQ(summary.rfind(required, 0), 0u) << summary.substr(0, 200);
  for (const char* col : {"median_center_error", "median_radius_error", "rmse_center",
                          "bias_radius", "q_mean_ratio", "q_median_ratio"}) {
    EXPECT_NE(summary.find(col), std::string::npos) << col;
  }
  EXPECT_NE(summary.find("\nb,m2,20,0.2,90,200,29,0.145,"), std::string::npos);  // 29 = ⌈200/7⌉
  const std::string trials = test::read_text_file(dir / "trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 1 + 2 * 200 * 3);
  EXPECT_NE(test::read_text_file(dir / "manifest.json").find("\"experiment\": \"toy\""),
            std::string::npos);
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  fs::remove_all(dir);
}

TEST(Output, KilledWriterLeavesNoCompleteLookingPartialFile) {
  // A child rewrites a large file in a loop; it is SIGKILLed at several points. Whatever exists
  // under the final name afterwards must be a complete copy (the atomic rename guarantee).
  const fs::path dir = fs::temp_directory_path() / ("arcid_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string contents = std::string(8 << 20, 'x') + "END\n";
  for (const int delay_ms : {1, 5, 20, 60}) {
    const fs::path target = dir / ("out" + std::to_string(delay_ms) + ".csv");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (;;) write_file_atomic(target, contents);
    }
    ::usleep(static_cast<useconds_t>(delay_ms) * 1000);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (fs::exists(target)) {
      EXPECT_EQ(fs::file_size(target), contents.size());
    }
  }
  fs::remove_all(dir);
}

TEST(Output, FormatsRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::stod(format_double(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_double(std::nan("")), "nan");
  CsvTable t({"a", "b"});
  t.add("x,y").add(2.5);
  t.end_row();
  EXPECT_EQ(t.text(), "a,b\n\"x,y\",2.5\n");
  t.add(1.0);
  EXPECT_THROW(t.end_row(), std::logic_error);
}

}  // namespace
}  // namespace arcid::exp
