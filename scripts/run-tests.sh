#!/usr/bin/env bash
# Fresh machine to green tests: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# Unity batches (CMake's UNITY_BUILD): each target's sources compile in groups,
# so the templates of gtest, Eigen and nlohmann/json are instantiated once per
# group instead of once per file; a fresh build takes about a third of the time
# (docs/hardening.md). A plain `cmake -S . -B build` compiles file by file, for
# quick rebuilds while editing.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON
cmake --build build -j"$(nproc)"
# Every test has a time limit so that a hang fails instead of stalling CI.
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 300

