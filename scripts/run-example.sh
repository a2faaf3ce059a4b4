#!/usr/bin/env bash
# Fresh machine to the main job: install what is missing, build, and run the
# whole chain (refine, settle, analyse, plan) on the bundled pile of 20 detected
# cartons in a 20-foot container, then show the true pile's analysis beside it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON > /dev/null  # as scripts/run-tests.sh
cmake --build build -j"$(nproc)" --target unpile_cli
build/bin/unpile run examples/boxes20_detected.json --out build/boxes20_report.json
echo
echo "the true pile, for comparison (objects grouped by removal cost):"
build/bin/unpile analyze examples/boxes20_truth.json --format table
echo "full JSON report (refined scene, analysis, plan): build/boxes20_report.json"
