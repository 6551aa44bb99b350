#!/usr/bin/env bash
# Sets up what is missing, builds the slidingarm program (Release) and starts it.
# Arguments are passed to slidingarm.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target slidingarm  # only what it runs, not the tests
exec ./build/release/app/slidingarm "$@"
