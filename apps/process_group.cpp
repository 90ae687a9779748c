#include "process_group.hpp"

#include <cstdlib>

#ifdef ARCID_WITH_MPI
#include <mpi.h>
#endif

namespace arcid::cli {
namespace {

ProcessGroup g_group;
bool g_mpi_started = false;

#ifdef ARCID_WITH_MPI
void mpi_barrier() { MPI_Barrier(MPI_COMM_WORLD); }

// Open MPI, MPICH and Slurm launchers set one of these in every rank's environment; without
// them arcid runs as one process and never touches MPI (no singleton start-up cost).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}
#endif

}  // namespace

void init_process_group([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef ARCID_WITH_MPI
  if (!launched_by_mpi()) return;
  int provided = 0;
  // Only the main thread calls MPI (OpenMP workers never do): FUNNELED suffices.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  g_mpi_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_group.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_group.size);
  g_group.barrier = &mpi_barrier;
#endif
}

void finalize_process_group() {
#ifdef ARCID_WITH_MPI
  if (g_mpi_started) MPI_Finalize();
#endif
  g_mpi_started = false;
}

const ProcessGroup& process_group() { return g_group; }

}  // namespace arcid::cli
