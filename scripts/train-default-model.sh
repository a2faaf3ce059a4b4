#!/usr/bin/env bash
# Trains the shipped support model, data/models/default.model, bit for bit:
#   scripts/train-default-model.sh [UNPILE] [WORK_DIR]
# UNPILE: the unpile program (default build/bin/unpile); WORK_DIR: where the
# piles, the dataset and the report go (default build/default-model). About
# 10 minutes on one core, most of it generating the piles; run again with the
# same WORK_DIR it keeps the piles it has (generate --resume).
#
# 60 piles (15 seeds x box, cylinder, barrel, mix) of 20 to 30 objects on a
# pallet, stacked so that the visible layer holds supports; 8 sets of 5
# detected objects from each visible layer; labels SUPP from `unpile analyze`;
# XGBoost trees chosen by 3-fold cross-validation (docs/evaluation.md).
set -euo pipefail
cd "$(dirname "$0")/.."
unpile=${1:-build/bin/unpile}
work=${2:-build/default-model}
mkdir -p "$work"
"$unpile" generate --count 15 --seed 1 --kind all --objects 20:30 --container pallet --threads 1 --resume \
  --out-dir "$work/piles"
"$unpile" dataset --piles "$work/piles" --detected 5 --sets-per-pile 8 --seed 1 --labels analysis \
  --out "$work/train.csv"
mkdir -p data/models
"$unpile" learn "$work/train.csv" --model gbdt --seed 1 --folds 3 --out data/models/default.model \
  --report "$work/learn.json"
echo "data/models/default.model: $(wc -c < data/models/default.model) bytes (report: $work/learn.json)" >&2
