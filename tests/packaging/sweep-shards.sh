#!/usr/bin/env bash
# The cluster pattern, locally: packaging/cluster/sweep-slurm.sh as two array tasks
# (separate processes), merged, equals the one-process sweep byte for byte.
set -euo pipefail
exe=$1 script=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(:paper-sine --controllers smc,nftsmc-t2 --plant analytic --duration 0.5
      --vary uncertainty.percent=-10:10:3 --vary disturbance.amplitude=0:2:2)
"$exe" sweep "${args[@]}" --quiet --out "$work/whole" >/dev/null
for k in 1 2; do
  SLIDINGARM=$exe SWEEP_PARTS=$work/parts SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=2 \
    SLURM_CPUS_PER_TASK=1 "$script" "${args[@]}" >/dev/null
done
"$exe" sweep --merge "$work/parts/2" "$work/parts/1" --out "$work/merged" >/dev/null
cmp "$work/whole/sweep.csv" "$work/merged/sweep.csv"
echo "sweep-slurm.sh: 2 array tasks merged = one process ($(wc -l <"$work/whole/sweep.csv") lines)"
