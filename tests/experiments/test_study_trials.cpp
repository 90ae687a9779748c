// The per-trial functions of study_trials.hpp are what the studies run: replaying a trial gives
// the study's own trials.csv row, bit for bit (so arcid-bench's trial/<experiment> rows measure
// the experiment's work, and any single trial can be reproduced alone).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/output.hpp"
#include "arcid/experiments/study_trials.hpp"
#include "csv_rows.hpp"

namespace arcid::exp {
namespace {

namespace fs = std::filesystem;

TEST(StudyTrials, ReplayedCircle2TrialIsTheStudysRow) {
  const std::vector<Circle2Method> chosen = {*find_circle2_method("kasa"),
                                             *find_circle2_method("hyper")};
  const MethodSet methods{chosen};
  RunConfig cfg;
  cfg.trials = 3;
  cfg.threads = 1;
  cfg.progress = false;
  cfg.quick = true;  // no timing.csv repetitions
  const fs::path dir =
      fs::temp_directory_path() / ("arcid_study_trials_" + std::to_string(::getpid()));
  find_experiment("fitter-comparison")->run(cfg, methods, dir);
  const std::string csv = test::read_text_file(dir / "trials.csv");
  const std::vector<Circle2Cell> cells = circle2_cells("fitter-comparison", false);
  ASSERT_FALSE(cells.empty());
  int replayed = 0;
  for (const Circle2Cell& cell : cells) {
    for (std::int64_t t = 0; t < cfg.trials; ++t) {
      std::vector<TrialRecord> out(chosen.size());
      run_circle2_trial(cell, methods, cfg.seed, t, out);
      for (std::size_t m = 0; m < out.size(); ++m) {
        CsvTable row({"scenario", "method", "trial", "status", "failed", "iterations",
                      "center_error", "radius_error", "q"});
        row.add(cell.scenario.name).add(chosen[m].name).add(static_cast<long long>(t));
        row.add(to_string(out[m].status)).add(out[m].failed ? 1 : 0).add(out[m].iterations);
        row.add(out[m].center_error).add(out[m].radius_error).add(out[m].q);
        row.end_row();
        const std::string text = row.text();
        const std::string line = text.substr(text.find('\n') + 1);
        EXPECT_NE(csv.find(line), std::string::npos) << line;
        ++replayed;
      }
    }
  }
  EXPECT_EQ(replayed, 3 * 3 * 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace arcid::exp
