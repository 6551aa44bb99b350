#!/usr/bin/env bash
# Runs the window offscreen through one simulated hour as fast as possible and
# prints its resident set once a second (the memory figure of docs/performance.md).
# Usage: scripts/measure-window-memory.sh [path/to/slidingarm]
set -euo pipefail
bin=${1:-build/release/app/slidingarm}
scenario=$(mktemp --suffix=.json)
trap 'rm -f "$scenario"' EXIT
echo '{"schema": 1, "description": "one simulated hour", "loop": {"duration": 3600}}' >"$scenario"
QT_QPA_PLATFORM=offscreen "$bin" gui --fresh --scenario "$scenario" --speed 0 --run-for 3600 \
    --quit >/dev/null 2>&1 &
pid=$!
start=$(date +%s)
echo "wall_s rss_kB"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [[ -n "$rss" ]] && echo "$(( $(date +%s) - start )) $rss"
  sleep 1
done
wait "$pid"
