#!/usr/bin/env bash
# Sets up what is missing, builds the release build and starts slidingarm.
# Arguments are passed to slidingarm.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec ./build/release/app/slidingarm "$@"
