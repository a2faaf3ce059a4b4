#!/usr/bin/env bash
# The decision makers on held-out piles in the 20-foot container, scanned from
# the door (docs/evaluation.md, "Held-out piles in the container"):
#   scripts/evaluate-container.sh [UNPILE] [WORK_DIR]
# UNPILE: the unpile program (default build/bin/unpile); WORK_DIR: where the
# piles, datasets, models and reports go (default build/container-eval).
# Run again with the same WORK_DIR it keeps the piles it has (generate --resume).
#
# 32 held-out piles (seeds 1001-1008 x box, cylinder, barrel, mix) of 30 to 60
# objects in the container (thesis §5.5.1), 16 sets of m = 5 from each visible
# layer, analysis labels and the oracle's; the shipped model (gbdt trained on pallet piles)
# and rf, svm, mlp, gbdt retrained on container piles of seeds 1-15, beside
# the random and highest-centre-of-mass DMs (thesis §5.5.4).
set -euo pipefail
cd "$(dirname "$0")/.."
unpile=${1:-build/bin/unpile}
work=${2:-build/container-eval}
mkdir -p "$work"
piles() { "$unpile" generate --count "$1" --seed "$2" --kind all --objects 30:60 --threads 1 --resume --out-dir "$3"; }
rows() { "$unpile" dataset --piles "$1" --detected 5 --sets-per-pile 16 --seed 1 --labels analysis --out "$2"; }

piles 8 1001 "$work/test"
rows "$work/test" "$work/test.csv"
piles 15 1 "$work/train"
rows "$work/train" "$work/train.csv"
models=()
for m in rf svm mlp gbdt; do
  "$unpile" learn "$work/train.csv" --model $m --seed 1 --out "$work/$m.model" --report "$work/$m.json"
  models+=(--model "$work/$m.model")
done
"$unpile" evaluate --data "$work/test.csv" "${models[@]}" --model data/models/default.model \
  --out-dir "$work/evaluation"
scripts/evaluation_table.py "$work/evaluation" "$work/test.csv" > "$work/evaluation/table.md"
# the same sets judged by the oracle's labels (about 15 minutes: every removal simulated)
"$unpile" dataset --piles "$work/test" --detected 5 --sets-per-pile 16 --seed 1 --labels oracle \
  --oracle-dir "$work/test-oracle" --out "$work/test-oracle.csv"
"$unpile" evaluate --data "$work/test-oracle.csv" "${models[@]}" --model data/models/default.model \
  --out-dir "$work/evaluation-oracle"
scripts/evaluation_table.py "$work/evaluation-oracle" "$work/test-oracle.csv" > "$work/evaluation-oracle/table.md"
echo "tables: $work/evaluation/table.md, $work/evaluation-oracle/table.md" >&2
