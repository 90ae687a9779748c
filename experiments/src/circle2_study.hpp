// Internal: the Monte Carlo study shared by the 2D circle experiments. Each trial draws one
// noisy arc (its own random stream), every method fits the same points (paired comparison), and
// errors are measured against the ground truth and the per-trial KCR bound.
#pragma once

#include <filesystem>
#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/scenarios.hpp"

namespace arcid::exp {

// Runs the study and writes kcr.csv, trials.csv, summary.csv, manifest.json (+ timing.csv when
// `timing_repetitions` > 0: wall-clock ns per fit, the only non-deterministic output).
void run_circle2_study(const std::string& experiment, const std::string& reproduces,
                       const std::vector<Circle2Cell>& cells, const RunConfig& cfg,
                       const MethodSet& methods, std::int64_t trials,
                       const std::filesystem::path& dir, nlohmann::ordered_json options,
                       int timing_repetitions = 0);

}  // namespace arcid::exp
