#!/usr/bin/env bash
# The cluster pattern for a study, locally: packaging/cluster/study-slurm.sh as three array
# tasks (separate processes), merged, equals the study run in one process, file for file
# and byte for byte.
set -euo pipefail
exe=$1 script=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(:paper-table1 --controllers smc,ctc --plant analytic --duration 0.5 --objective rms
      --seeds 2 --evals-per-gain 4 --converge 3 --validate 3 --stress 2
      --budget "maxTorque<=60,chattering<=80" --fronts 40,80,160)
"$exe" study "${args[@]}" --quiet --out "$work/whole" >/dev/null
for k in 1 2 3; do
  SLIDINGARM=$exe STUDY_PARTS=$work/parts SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 \
    SLURM_CPUS_PER_TASK=1 "$script" "${args[@]}" >/dev/null
done
"$exe" study "${args[@]}" --merge "$work/parts/3" "$work/parts/1" "$work/parts/2" \
  --out "$work/merged" >/dev/null
diff -r "$work/whole" "$work/merged"
# A gap, an overlap and another plan are refused (exit 2), naming what is wrong.
refused() {  # EXPECTED-MESSAGE ARGS...
  local want=$1; shift
  if "$exe" study "$@" --out "$work/refused" 2>"$work/err" >/dev/null; then
    echo "accepted: $*"; exit 1
  fi
  grep -q "$want" "$work/err" || { echo "wanted '$want', got:"; cat "$work/err"; exit 1; }
}
refused "no shard holds" "${args[@]}" --merge "$work/parts/1" "$work/parts/3"
refused "two shards hold" "${args[@]}" --merge "$work/parts/1" "$work/parts/1" "$work/parts/2" \
  "$work/parts/3"
refused "another plan" "${args[@]}" --draw-seed 3 --merge "$work/parts/1" "$work/parts/2" \
  "$work/parts/3"
[ ! -e "$work/refused" ] || { echo "a refused merge wrote $work/refused"; exit 1; }
echo "study-slurm.sh: 3 array tasks merged = one process ($(ls "$work/whole" | wc -l) files," \
  "$(($(wc -l <"$work/whole/searches.csv") - 1)) searches)"
