// The design check set beside the seed's reported numbers (SeedDesignValues), as sentences:
// whether the leg-length range, the seed-mode force and speed reproduce the seed to its printed
// digits, and what the constrained mode changes. Computed once here and printed by both
// `arcid robot design` and the report.
#pragma once

#include <string>
#include <vector>

#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/geometry.hpp"

namespace arcid {

// Every named assumption of the geometry in force (the STJ reading, frames, joint placement,
// axis signs, the locked slide), as sentences.
std::vector<std::string> design_assumptions(const RobotGeometry& g);

// `check` was run with the requirements `r`; the comparison with the seed holds only for the
// seed's requirements (DesignRequirements{}), and says so otherwise.
std::vector<std::string> design_findings(const DesignCheck& check, const DesignRequirements& r);

}  // namespace arcid
