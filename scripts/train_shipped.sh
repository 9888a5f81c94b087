#!/usr/bin/env bash
# How the shipped `small` checkpoints and everything under results/synth-small/ are made, on 2 CPU cores.
# Usage: bash scripts/train_shipped.sh [DATA_DIR] [RUNS_DIR] [JOB ...]     (resumable: rerun it to continue)
#
# One schedule for every job: 2,400 steps of batch 2, AdamW 5e-4, 50 warm-up steps, cosine; bf16 autocast
# where the CPU has AMX or AVX512-BF16 (there it is ~1.4x faster per step), fp32 elsewhere (an AVX512 Xeon
# without BF16 emulates it: a step is 2.5x slower); AMP=bf16|off overrides, DEVICE=cuda trains on a GPU. A job is NAME=VARIANT@RECIPE (model.config.VARIANTS, RECIPES): the recipe comparison of issue 16 is
# mmr_fmm under each recipe; the ablation variants use the shipped recipe; `baseline` trains on full views.
# Each finished job leaves results/synth-small/s2400/NAME/: results.json/md/csv + plot (the paper protocol),
# losses.csv and training.json (the run's record), so the report needs no runs/ folder and a later session on
# a fresh machine only trains what is missing. Two lanes run side by side with one thread each (on 2 cores
# that trains ~35 % faster than one run with two threads); name jobs on the command line to run only those
# (one lane). Overrides of the paper's optimiser: no pretrained backbone can be downloaded here, so the
# backbone trains from scratch at the full learning rate, and a higher lr (5e-4) suits the short schedule.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:-data-cache/synth2}
RUNS=${2:-runs}
shift $(( $# < 2 ? $# : 2 ))
RESULTS=results/synth-small
OUTS=$RESULTS/s2400
M2OCC=.venv/bin/m2occ
STEPS=${STEPS:-2400}
MAX_MINUTES=${MAX_MINUTES:-0}   # > 0: each run stops (resumably) after this many minutes
SHIPPED_RECIPE=${SHIPPED_RECIPE:-both}
DEVICE=${DEVICE:-cpu}
if [ -z "${AMP:-}" ]; then
  if [ "$DEVICE" = cuda ] || grep -qE 'amx_bf16|avx512_bf16' /proc/cpuinfo; then AMP=bf16; else AMP=off; fi
fi
[ -f "$DATA/infos_val.pkl" ] || $M2OCC synth --n 200 --split val --out "$DATA"
[ -f "$DATA/infos_train.pkl" ] || $M2OCC synth --n 1200 --split train --out "$DATA"
COMMON=(--config small --data "$DATA" --batch-size 2 --lr 5e-4 --backbone-lr-mult 1.0 --warmup 50 --steps "$STEPS"
        --threads 1 --amp "$AMP" --device "$DEVICE" --max-minutes "$MAX_MINUTES" --no-progress)

finished() {  # the run reached its target steps (not stopped early by --max-minutes)
  [ -f "$1/model.json" ] && .venv/bin/python -c "import json,sys; t=json.load(open(sys.argv[1]))['training']; \
sys.exit(0 if t['steps'] >= t['target_steps'] else 1)" "$1/model.json"
}

job() {  # NAME=VARIANT@RECIPE: train, evaluate with the paper protocol, keep the record next to the results
  local name=${1%%=*} spec=${1#*=}
  local variant=${spec%@*} recipe=${spec#*@} run=$RUNS/small-$name dest=$OUTS/$name
  [ -f "$dest/results.json" ] && [ -f "$dest/training.json" ] && return 0
  finished "$run" || OMP_NUM_THREADS=1 $M2OCC train "${COMMON[@]}" --variant "$variant" --recipe "$recipe" --out "$run"
  finished "$run" || { echo "$name: stopped early; rerun to continue" >&2; return 0; }
  OMP_NUM_THREADS=1 $M2OCC eval --checkpoint "$run/model.safetensors" --data "$DATA" --protocol paper \
    --out "$dest" --no-progress
  cp "$run/losses.csv" "$dest/losses.csv"
  .venv/bin/python -c "import json,sys; json.dump(json.load(open(sys.argv[1]))['training'], open(sys.argv[2], 'w'), \
indent=1)" "$run/model.json" "$dest/training.json"
}

lane() { for j in "$@"; do job "$j"; done; }
R=$SHIPPED_RECIPE
if [ $# -gt 0 ]; then
  lane "$@"
else
  lane baseline=baseline@rvm mmr_fmm-split=mmr_fmm@split mmr-$R=mmr@$R baseline_rvm-$R=baseline_rvm@$R &
  lane mmr_fmm-both=mmr_fmm@both mmr_fmm-rvm=mmr_fmm@rvm mmr_fmm_multi-$R=mmr_fmm_multi@$R &
  wait
fi
if finished "$RUNS/small-mmr_fmm-$R" && finished "$RUNS/small-baseline"; then
  .venv/bin/python scripts/ship_models.py "$RUNS/small-mmr_fmm-$R:m2occ-small" "$RUNS/small-baseline:surroundocc-small" \
    --default m2occ-small --data "$DATA"
  .venv/bin/python scripts/report.py "$RESULTS" "$DATA" "$RUNS"
fi
