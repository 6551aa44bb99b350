#!/usr/bin/env bash
# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (Debug).
# About 14 minutes on a 2-core machine, so not part of ./scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/deps.sh --test
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan --parallel 2
