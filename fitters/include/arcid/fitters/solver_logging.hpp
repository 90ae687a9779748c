// The solver library's own log (Ceres writes through glog to stderr).
#pragma once

namespace arcid {

// Raises the log threshold to errors, unless the environment sets GLOG_minloglevel: Ceres logs
// a warning each time a trial step's factorization fails and LM retries with more damping
// (routine on the ill-conditioned 2R fit), which says nothing about a result; errors still
// print. For programs (the command line); the library never calls it itself, since the
// threshold is process-wide.
void quiet_solver_warnings();

}  // namespace arcid
