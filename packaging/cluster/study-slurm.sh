#!/usr/bin/env bash
# One shard of a `slidingarm study` per Slurm array task. Submit with the study's own
# arguments after the script, then merge the parts, with the same arguments, once every
# task has finished:
#
#   sbatch --array=1-8 --cpus-per-task=4 study-slurm.sh :paper-table1 --plant analytic
#   slidingarm study :paper-table1 --plant analytic --merge parts/* --out study
#
# The merged study equals the one run whole, byte for byte (docs/study.md). Locally the
# same pattern runs with GNU parallel:
#   parallel SLURM_ARRAY_TASK_ID={} SLURM_ARRAY_TASK_COUNT=8 ./study-slurm.sh ... ::: $(seq 8)
#SBATCH --job-name=slidingarm-study
#SBATCH --output=slidingarm-study-%A_%a.log
set -euo pipefail
k=${SLURM_ARRAY_TASK_ID:?"run as a Slurm array task (sbatch --array=1-N)"}
n=${SLURM_ARRAY_TASK_COUNT:?"run as a Slurm array task (sbatch --array=1-N)"}
out=${STUDY_PARTS:-parts}/$k
exec "${SLIDINGARM:-slidingarm}" study "$@" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-0}" \
  --quiet --out "$out"
