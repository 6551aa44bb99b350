#!/usr/bin/env bash
# One shard of a `slidingarm sweep` per Slurm array task. Submit with the sweep's own
# arguments after the script, then merge the parts once every task has finished:
#
#   sbatch --array=1-8 --cpus-per-task=4 sweep-slurm.sh :paper-table1 \
#       --vary uncertainty.percent=-50:50:41 --vary disturbance.amplitude=0:10:41
#   slidingarm sweep --merge parts/* --out merged
#
# Locally the same pattern runs with GNU parallel:
#   parallel SLURM_ARRAY_TASK_ID={} SLURM_ARRAY_TASK_COUNT=8 ./sweep-slurm.sh ... ::: $(seq 8)
#SBATCH --job-name=slidingarm-sweep
#SBATCH --output=slidingarm-sweep-%A_%a.log
set -euo pipefail
k=${SLURM_ARRAY_TASK_ID:?"run as a Slurm array task (sbatch --array=1-N)"}
n=${SLURM_ARRAY_TASK_COUNT:?"run as a Slurm array task (sbatch --array=1-N)"}
out=${SWEEP_PARTS:-parts}/$k
exec "${SLIDINGARM:-slidingarm}" sweep "$@" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-0}" \
  --quiet --out "$out"
