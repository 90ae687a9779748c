// The whole generators module: seeded, reproducible Monte Carlo scenarios (arcid::gen).
#pragma once

#include "arcid/generators/ankle_protocol.hpp"
#include "arcid/generators/arcs.hpp"
#include "arcid/generators/engine.hpp"
#include "arcid/generators/noise.hpp"
