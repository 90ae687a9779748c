#!/bin/bash
# A large noise-arc-sweep on a Slurm cluster: 8 nodes × 1 rank, each rank using all cores of its
# node with OpenMP. The output folder must be on a file system every node sees (the ranks meet
# in its .units/ folder). Resubmit the same script after a failure or time-out: --resume keeps
# every finished work unit.
#SBATCH --job-name=arcid-sweep
#SBATCH --nodes=8
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=04:00:00
#SBATCH --output=arcid-sweep-%j.log

set -euo pipefail
OUT=${OUT:-$HOME/arcid-runs/noise-arc-sweep-1e5}
RESUME=()
[ -d "$OUT/.units" ] && RESUME=(--resume)
export OMP_PROC_BIND=close OMP_PLACES=cores
srun --mpi=pmix build/bin/arcid run noise-arc-sweep --trials 100000 --seed 1 \
  --threads "$SLURM_CPUS_PER_TASK" --out "$OUT" "${RESUME[@]}"
build/bin/arcid report --in "$(dirname "$OUT")"
