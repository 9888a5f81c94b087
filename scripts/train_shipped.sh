#!/usr/bin/env bash
# How the shipped `small` checkpoints and the results under results/synth-small/ were made (2 CPU cores).
# Usage: bash scripts/train_shipped.sh [DATA_DIR] [RUNS_DIR]
# Overrides of the paper's optimiser (lr 2e-4, backbone x0.1): no pretrained backbone can be downloaded
# here, so the backbone trains from scratch at the full learning rate, and a higher lr (5e-4) makes the
# short CPU schedule converge.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:-data-cache/synth}
RUNS=${2:-runs}
M2OCC=.venv/bin/m2occ
[ -f "$DATA/infos_train.pkl" ] || $M2OCC synth --n 800 --split train --out "$DATA"
[ -f "$DATA/infos_val.pkl" ] || $M2OCC synth --n 150 --split val --out "$DATA"
COMMON=(--config small --data "$DATA" --batch-size 2 --lr 5e-4 --backbone-lr-mult 1.0 --warmup 50 --no-progress)
MAIN_STEPS=${MAIN_STEPS:-900}
ABL_STEPS=${ABL_STEPS:-200}
# The two shipped models: same data, same schedule.
for v in mmr_fmm baseline; do
  $M2OCC train "${COMMON[@]}" --variant $v --steps "$MAIN_STEPS" --out "$RUNS/small-$v"
done
# The ablation (shorter runs, all with the same schedule).
for v in baseline baseline_rvm mmr mmr_fmm mmr_fmm_multi; do
  $M2OCC train "${COMMON[@]}" --variant $v --steps "$ABL_STEPS" --out "$RUNS/ablation-$v"
done
