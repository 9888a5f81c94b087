#!/usr/bin/env bash
# How the shipped `small` checkpoints and everything under results/synth-small/ are made, on 2 CPU cores.
# Usage: bash scripts/train_shipped.sh [DATA_DIR] [RUNS_DIR]      (resumable: rerun it to continue)
#
# One schedule for all five ablation variants (baseline, baseline_rvm, mmr, mmr_fmm, mmr_fmm_multi);
# the two shipped models are that schedule's `mmr_fmm` (m2occ-small) and `baseline` (surroundocc-small).
# Two training lanes run side by side with one thread each (on 2 cores that trains ~35 % faster than one
# run with two threads). Overrides of the paper's optimiser: no pretrained backbone can be downloaded
# here, so the backbone trains from scratch at the full learning rate, and a higher lr (5e-4) makes the
# short CPU schedule converge.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:-data-cache/synth2}
RUNS=${2:-runs}
RESULTS=results/synth-small
M2OCC=.venv/bin/m2occ
STEPS=${STEPS:-1200}
MAX_MINUTES=${MAX_MINUTES:-0}   # > 0: each run stops (resumably) after this many minutes
[ -f "$DATA/infos_val.pkl" ] || $M2OCC synth --n 200 --split val --out "$DATA"
[ -f "$DATA/infos_train.pkl" ] || $M2OCC synth --n 1200 --split train --out "$DATA"
COMMON=(--config small --data "$DATA" --batch-size 2 --lr 5e-4 --backbone-lr-mult 1.0 --warmup 50 --steps "$STEPS"
        --threads 1 --max-minutes "$MAX_MINUTES" --no-progress)

finished() {  # the run reached its target steps (not stopped early by --max-minutes)
  [ -f "$1/model.json" ] && .venv/bin/python -c "import json,sys; t=json.load(open(sys.argv[1]))['training']; \
sys.exit(0 if t['steps'] >= t['target_steps'] else 1)" "$1/model.json"
}

run() {  # train one variant, then evaluate it (the paper protocol for the shipped pair, else the ablation's)
  local v=$1 protocol=ablation dest=$RESULTS/ablation/$1
  finished "$RUNS/small-$v" || OMP_NUM_THREADS=1 $M2OCC train "${COMMON[@]}" --variant "$v" --out "$RUNS/small-$v"
  finished "$RUNS/small-$v" || { echo "$v: stopped early; rerun to continue" >&2; return 0; }
  if [ "$v" = baseline ] || [ "$v" = mmr_fmm ]; then protocol=paper; dest=$RESULTS/$v; fi
  [ -f "$dest/results.json" ] && [ "$dest/results.json" -nt "$RUNS/small-$v/model.safetensors" ] && return 0
  OMP_NUM_THREADS=1 $M2OCC eval --checkpoint "$RUNS/small-$v/model.safetensors" --data "$DATA" --protocol "$protocol" \
    --out "$dest" --no-progress
  if [ "$protocol" = paper ]; then  # the ablation table reads the same run (the paper protocol is a superset)
    mkdir -p "$RESULTS/ablation/$v" && cp "$dest"/results.* "$dest"/iou_vs_missing.png "$RESULTS/ablation/$v/"
  fi
}

lane() { for v in "$@"; do run "$v"; done; }
lane baseline baseline_rvm mmr_fmm_multi &
lane mmr_fmm mmr &
wait
if finished "$RUNS/small-mmr_fmm" && finished "$RUNS/small-baseline"; then
  .venv/bin/python scripts/ship_models.py "$RUNS/small-mmr_fmm:m2occ-small" "$RUNS/small-baseline:surroundocc-small" \
    --default m2occ-small --data "$DATA"
  .venv/bin/python scripts/report.py "$RESULTS" "$DATA" "$RUNS"
fi
