// Random engines for the Monte Carlo generators. The engine is always an explicit argument; there
// is no global or time-seeded engine. Boost.Random is used (not std::) because its engines and
// distributions give the same numbers on every platform for a given Boost version.
#pragma once

#include <boost/random/mersenne_twister.hpp>
#include <cstdint>

namespace arcid::gen {

using Engine = boost::random::mt19937_64;

// The 64-bit seed of one trial's stream: the three indices are chained through the splitmix64
// finaliser (Steele, Lea & Flood 2014), so nearby indices give unrelated seeds.
std::uint64_t trial_seed(std::uint64_t master_seed, std::uint64_t scenario_id, std::uint64_t trial);

// An independent stream per (master seed, scenario id, trial index): a trial's numbers depend on
// these three values only, never on how many threads run or in which order trials are made.
Engine trial_engine(std::uint64_t master_seed, std::uint64_t scenario_id, std::uint64_t trial);

}  // namespace arcid::gen
