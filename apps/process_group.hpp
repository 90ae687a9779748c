// The processes that share one run: a single process, or the ranks of an MPI job when arcid is
// built with ARCID_WITH_MPI and started by mpirun. Work is split by the runner's work units
// (static round-robin over ranks, see experiments/runner.hpp); results meet in the unit files
// and rank 0 writes the outputs.
#pragma once

namespace arcid::cli {

struct ProcessGroup {
  int rank = 0;
  int size = 1;
  void (*barrier)() = nullptr;
};

// Joins the MPI job when launched by mpirun (detected from its environment); otherwise a group
// of one. Safe to call once, before any subcommand runs.
void init_process_group(int& argc, char**& argv);
void finalize_process_group();
const ProcessGroup& process_group();

}  // namespace arcid::cli
