#!/bin/sh
# A Monte Carlo campaign on a Slurm cluster: one MPI rank per task, one thread each.
#   sbatch --ntasks=64 tools/slurm/auv-mc.sbatch [CONTROLLER] [SCENARIO] [RUNS] [OUTDIR]
# Build first on the cluster (make MPI=1: build/mpi/bin/auv-mc against the cluster's Open
# MPI), from the checkout's top folder, which sbatch's working directory must be. Every rank
# computes its block of runs; rank 0 writes OUTDIR. The numbers equal a single-process run
# with the same seed, bit for bit (README: Monte Carlo and MPI).
# Off a cluster, SRUN stands in for srun: SRUN="mpirun -np 2" sh tools/slurm/auv-mc.sbatch
#SBATCH --job-name=auv-mc
#SBATCH --ntasks=32
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=auv-mc-%j.log
set -eu
CONTROLLER=${1:-config/controller/smc-ga.yaml}
SCENARIO=${2:-config/scenario/test-case-1.yaml}
RUNS=${3:-10000}
OUT=${4:-out/mc-${SLURM_JOB_ID:-local}}
SRUN=${SRUN:-srun}
BIN=${AUV_MC:-build/mpi/bin/auv-mc}
[ -x "$BIN" ] || { echo "auv-mc.sbatch: $BIN not found: run 'make MPI=1' first" >&2; exit 2; }
mkdir -p "$OUT"
# shellcheck disable=SC2086
$SRUN "$BIN" --controller "$CONTROLLER" --scenario "$SCENARIO" --runs "$RUNS" --jobs 1 \
    --out "$OUT" ${AUV_MC_ARGS:-}
