#!/usr/bin/env bash
# Fresh machine to the main job: install what is missing, build, and refine the
# bundled noisy pile of 20 boxes in a 20-foot container, printing a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DUNPILE_BUILD_TESTS=OFF -DUNPILE_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build -j"$(nproc)" --target unpile_cli
build/bin/unpile refine examples/boxes20_noisy.json --summary --out build/boxes20_refined.json
build/bin/unpile compare build/boxes20_refined.json examples/boxes20_truth.json --initial examples/boxes20_noisy.json
echo "refined scene written to build/boxes20_refined.json"
