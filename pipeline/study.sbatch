#!/bin/bash
# The study (pipeline/study.yaml: 7 fines contents x 10 pressures, 92 runs)
# inside one SLURM allocation of a 32-core node, with the local executor:
# 16 stage programs at once, 2 OpenMP threads each. Submit from the
# repository's root: `sbatch pipeline/study.sbatch`. The study's shears
# take hours to days (README, "Presets and their cost"); when the time limit
# stops it, submit it again: finished runs are kept, only the rest run.
# For a whole cluster instead, see README ("On a cluster: SLURM"):
#   build/bin/triax run pipeline/study.yaml --executor slurm --store /shared/triax-store
#SBATCH --job-name=triax-study
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=32
#SBATCH --mem=32G
#SBATCH --time=7-00:00:00
#SBATCH --output=triax-study-%j.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
# Threads stay on their cores (each program's threads are its own).
export OMP_PROC_BIND=close OMP_PLACES=cores
store=${TRIAX_STORE:-$PWD/.triax}
srun --ntasks=1 --cpus-per-task="$SLURM_CPUS_PER_TASK" \
  build/bin/triax run pipeline/study.yaml -j 16 --store "$store"
build/bin/triax status pipeline/study.yaml --store "$store"
