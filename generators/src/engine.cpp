#include "arcid/generators/engine.hpp"

namespace arcid::gen {
namespace {

// splitmix64: add the golden-ratio increment, then the variant-13 finaliser (a bijection of the
// 64-bit integers with full avalanche).
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t trial_seed(std::uint64_t master_seed, std::uint64_t scenario_id,
                         std::uint64_t trial) {
  return splitmix64(splitmix64(splitmix64(master_seed) ^ scenario_id) ^ trial);
}

Engine trial_engine(std::uint64_t master_seed, std::uint64_t scenario_id, std::uint64_t trial) {
  return Engine(trial_seed(master_seed, scenario_id, trial));
}

}  // namespace arcid::gen
