#!/usr/bin/env bash
# Sets up what is missing, builds with warnings as errors and runs the whole
# test suite through CTest. Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh --test
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci --parallel 2
