// Internal: the Monte Carlo study of ankle-axis identification shared by the simulated (Fig. 5)
// and experimental (Fig. 6) protocols. Each trial draws the two arcs of the marker P8 (DP arc
// about the UAJ, IE arc about the STJ) from the ankle model, every method identifies both axes
// from the same points, and errors are measured against the model's axes and D-H parameters.
#pragma once

#include <filesystem>
#include <string>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/records.hpp"
#include "arcid/experiments/scenarios.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/generators/ankle_protocol.hpp"

namespace arcid::exp {

// The errors of one axis estimate from the noisy `arc` about its true axis: centre and radius
// error, q and the per-parameter KCR ratios of the circle (noise σ per coordinate), the axis
// angle (degrees) and the distance of the true centre from the estimated axis. Leaves the
// status, iterations and failure flag to the caller.
void measure_axis_errors(const AxisEstimate& estimate, const gen::Arc3Trial& arc, double sigma,
                         TrialRecord& r);

// The study's scenarios on `protocol`: σ = 0.04 mm (the seed's value) and 0.4 mm.
std::vector<AnkleCell> identification_cells(const gen::AnkleProtocolSpec& protocol);

void run_identification_study(const std::string& experiment, const std::string& reproduces,
                              const gen::AnkleProtocolSpec& protocol, const RunConfig& cfg,
                              const MethodSet& methods, std::int64_t trials,
                              const std::filesystem::path& dir);

}  // namespace arcid::exp
