#!/bin/sh
# The GA with the robust fitness (each fitness over drawn plants) on a Slurm cluster: every
# rank runs the same GA and evaluates its block of each generation's new chromosomes.
#   sbatch --ntasks=64 tools/slurm/auv-ga.sbatch [PLANTS] [OUT.yaml]
# Build first with make MPI=1. PLANTS drawn per fitness (ga.plants.count; 0: the paper's
# fitness). Off a cluster: SRUN="mpirun -np 2" sh tools/slurm/auv-ga.sbatch 8 /tmp/x.yaml
#SBATCH --job-name=auv-ga
#SBATCH --ntasks=32
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=auv-ga-%j.log
set -eu
PLANTS=${1:-100}
OUT=${2:-out/smc-ga-robust-${SLURM_JOB_ID:-local}.yaml}
SRUN=${SRUN:-srun}
BIN=${AUV_GA:-build/mpi/bin/auv-ga}
[ -x "$BIN" ] || { echo "auv-ga.sbatch: $BIN not found: run 'make MPI=1' first" >&2; exit 2; }
# shellcheck disable=SC2086
$SRUN "$BIN" --plane both --jobs 1 --set ga.plants.count="$PLANTS" --out "$OUT" \
    --history "${OUT%.yaml}-history.csv" ${AUV_GA_ARGS:-}
