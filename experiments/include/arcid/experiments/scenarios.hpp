// The seeded trials of the Monte Carlo experiments, for callers that score their own method on
// exactly the data an experiment's methods see (e.g. the Python module's generators). The
// experiments draw their trials through these same functions.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "arcid/experiments/records.hpp"
#include "arcid/generators/ankle_protocol.hpp"
#include "arcid/generators/arcs.hpp"
#include "arcid/generators/noise.hpp"

namespace arcid::exp {

// One scenario of a 2D circle study: the arc and the noise of its trials.
struct Circle2Cell {
  Scenario scenario;  // name, n_points, sigma, reported parameters
  gen::Arc2Spec arc;
  gen::NoiseModel noise;
};

// The scenarios of a 2D circle experiment ("fitter-comparison", "noise-arc-sweep"), at the size
// `arcid run --quick` uses when `quick`; empty for any other experiment.
std::vector<Circle2Cell> circle2_cells(std::string_view experiment, bool quick);

// Trial `trial` of `cell` under master seed `seed`: its own stream (gen::trial_engine with the
// scenario's name id), so it does not depend on which other trials are drawn.
gen::Arc2Trial draw_circle2_trial(const Circle2Cell& cell, std::uint64_t seed, std::int64_t trial);

// One scenario of an ankle identification study: the protocol and the noise σ (mm) per coordinate.
struct AnkleCell {
  Scenario scenario;
  gen::AnkleProtocolSpec protocol;
  double sigma = 0.0;
};

// The scenarios of "identification-simulated" or "identification-experimental"; empty otherwise.
std::vector<AnkleCell> ankle_cells(std::string_view experiment);

// Trial `trial` of `cell` on the default ankle model under master seed `seed`.
gen::AnkleTrial draw_ankle_trial(const AnkleCell& cell, std::uint64_t seed, std::int64_t trial);

}  // namespace arcid::exp
