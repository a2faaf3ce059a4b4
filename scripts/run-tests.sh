#!/usr/bin/env bash
# Fresh machine to green tests: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
# Every test has a time limit so that a hang fails instead of stalling CI.
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 300

