// One trial of each Monte Carlo study, exactly as the study's runner executes it (the studies
// call these functions per trial), so that a caller such as arcid-bench measures what a trial of
// the experiment costs, and a test can replay any single trial.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "arcid/experiments/axis_methods.hpp"
#include "arcid/experiments/records.hpp"
#include "arcid/experiments/scenarios.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid::exp {

// Trial `trial` of a 2D circle study's `cell` ("fitter-comparison", "noise-arc-sweep"): draws the
// arc (draw_circle2_trial), computes its KCR bound and fits it with every method of
// methods.circle2, measuring each into out[m] (out.size() == methods.circle2.size()).
void run_circle2_trial(const Circle2Cell& cell, const MethodSet& methods, std::uint64_t seed,
                       std::int64_t trial, std::span<TrialRecord> out);

// The identification studies' pipelines (plane method + 3D circle method, built from the
// methods' metadata) and their trial. Holds pointers into `methods`, which must outlive it.
class IdentificationTrials {
 public:
  explicit IdentificationTrials(const MethodSet& methods);
  ~IdentificationTrials();
  IdentificationTrials(const IdentificationTrials&) = delete;
  IdentificationTrials& operator=(const IdentificationTrials&) = delete;

  // The pipelines' labels ("svd+projected:riemann", ...), in the order of run()'s records.
  [[nodiscard]] std::vector<std::string> labels() const;

  // Trial `trial` of `cell`: draws both arcs (draw_ankle_trial) and identifies both axes with
  // every pipeline, measuring each into out[m] (out.size() == labels().size()).
  void run(const AnkleCell& cell, std::uint64_t seed, std::int64_t trial,
           std::span<TrialRecord> out) const;

 private:
  struct Pipelines;
  std::unique_ptr<const Pipelines> pipelines_;
};

// Trial `trial` of an axis-methods cell: draws the session (make_axis_methods_trial) and
// identifies both axes with every contender (identify_axes), into out[m] for contenders[m].
void run_axis_methods_trial(const AxisMethodsCell& cell, std::span<const AxisContender> contenders,
                            std::uint64_t seed, std::int64_t trial, std::span<TrialRecord> out);

}  // namespace arcid::exp
