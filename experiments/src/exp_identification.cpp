// identification-simulated — reproduces the dissertation's Fig. 5 (sec. 4.3): identification of
// the two ankle axes on the model, 41 inversion/eversion and 66 dorsi/plantarflexion points of
// the marker P8, Gaussian noise σ = 0.04 (model units, mm) and the digitizer-realistic 0.4 mm;
// the linear method (SVD plane + projected Riemann, and every other projected 2D fitter) against
// the nonlinear one (LM / TSVD-GN plane + constrained sphere) and the orthogonal-distance
// reference geometric3d.
//
// identification-experimental — the same on the experimental protocol of Fig. 6 (13 DP and 12 IE
// positions). The seed measured a real foot; we simulate its protocol on the model, which shows
// the seed's observation that fewer points widen the gap between methods.
#include "experiments_list.hpp"
#include "identification_study.hpp"

namespace arcid::exp {
namespace {

void run_simulated(const RunConfig& cfg, const MethodSet& methods,
                   const std::filesystem::path& dir) {
  const Experiment& self = *find_experiment("identification-simulated");
  run_identification_study("identification-simulated", std::string(self.reproduces),
                           gen::AnkleProtocolSpec::simulated(), cfg, methods, trials_for(self, cfg),
                           dir);
}

void run_experimental(const RunConfig& cfg, const MethodSet& methods,
                      const std::filesystem::path& dir) {
  const Experiment& self = *find_experiment("identification-experimental");
  run_identification_study("identification-experimental", std::string(self.reproduces),
                           gen::AnkleProtocolSpec::experimental(), cfg, methods,
                           trials_for(self, cfg), dir);
}

}  // namespace

Experiment identification_simulated_experiment() {
  return {"identification-simulated",
          "dissertation Fig. 5 (simulated identification)",
          "ankle protocol 66 DP + 41 IE points, σ 0.04 and 0.4 mm: linear vs nonlinear vs ML",
          3000,
          20,
          &run_simulated};
}

Experiment identification_experimental_experiment() {
  return {"identification-experimental",
          "dissertation Fig. 6 (experimental protocol, simulated on the model)",
          "13 DP + 12 IE positions, σ 0.04 and 0.4 mm: the gap between methods widens",
          3000,
          20,
          &run_experimental};
}

}  // namespace arcid::exp
