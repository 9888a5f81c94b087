#!/usr/bin/env bash
# How the shipped `small` checkpoints and everything under results/synth-small/ are made, on 2 CPU cores.
# Usage: bash scripts/train_shipped.sh [DATA_DIR] [RUNS_DIR] [JOB ...]     (resumable: rerun it to continue)
#
# Warm start: every job starts from one trained SurroundOcc baseline, INIT (the `surroundocc-small`
# shipped before this schedule: 1,200 steps on full views, sha256 df49418d...; taken from git history when
# model/checkpoints/ holds another model by then), and continues STEPS steps on one schedule: batch 2, AdamW
# lr 2e-4 with the backbone at x0.1 and weight decay 0.01 (the paper's optimiser for a pretrained trunk), 50
# warm-up steps, cosine to 0. The baseline continues too, on full views, for the same STEPS: the row every
# other is compared with. FMM prototypes start at zero (FMM = identity at step 0; measured against class
# means in results/synth-small/README.md). bf16 autocast where the CPU has AMX or AVX512-BF16, fp32 elsewhere
# (an AVX512 Xeon without BF16 emulates it, slower); AMP=bf16|off overrides, DEVICE=cuda trains on a GPU.
# A job is NAME=VARIANT@RECIPE (m2occ.model.network.config.VARIANTS, RECIPES), with +skip for MMR's strip skip (
# MMRConfig.strip_skip, train --mmr-strip-skip), run in their order of priority:
#   A baseline · B mmr_fmm@both · C mmr@both · D mmr_fmm@split · E mmr_fmm@rvm · F mmr_fmm_multi@both ·
#   G baseline_rvm@both
# one after another, one process with 2 threads (so the first jobs finish first and are committed at once).
# Each finished job leaves results/synth-small/warm$STEPS/NAME/: results.json/md/csv + plot (the paper
# protocol on the 200 val scenes, fp32 eager), losses.csv and training.json (the run's record), so the
# report needs no runs/ folder and a later session only trains what is missing. MAX_MINUTES > 0 stops each
# run resumably after that many minutes of its own training time; KEEP_EVERY > 0 keeps the weights every that
# many steps (RUN/snapshots/, what scripts/mmr_regions.py --over-steps reads). The long rows, in bf16
# autocast on every CPU (one precision for every row; a run resumes only in the one it started in, and a CPU
# without native bf16 emulates it, slowly):
#   AMP=bf16 STEPS=2400 KEEP_EVERY=600 bash scripts/train_shipped.sh DATA RUNS baseline_rvm-both=baseline_rvm@both \
#     mmr-both-skip=mmr@both+skip mmr_fmm-both-skip=mmr_fmm@both+skip baseline=baseline@rvm
# A run longer than one machine's life is carried in git: PARK=out copies each unfinished run's resumable state
# (state.*, losses.csv, init.json; not its snapshots) to $RESULTS/warm$STEPS/parked/NAME/ and trains nothing (commit
# it); a job whose RUN has no state, or an older one, starts from its parked one (PARK=in only restores them), and
# a finished job removes it. Snapshots stay behind: measure them first (scripts/mmr_regions.py --over-steps keeps
# what it measured).
# A finished job's weights live on the machine that trained it (a new one has only its results): WEIGHTS=1 trains
# again every listed job whose RUN has no finished weights, from the same init on the same schedule, to ship them.
# Training repeats itself on one CPU model, precision and thread count (B retrained on warm2400: all 2,400 rows of
# losses.csv equal to the last digit), yet the weights file need not be the same bytes (that B's sha256 differed),
# so a job whose new weights are not the ones its results.json measured is evaluated afresh, its results replaced.
# (A's and B's 2,400-step weights are shipped: model/checkpoints/surroundocc-small.* and m2occ-small.*, the bytes
# warm2400's results measured. report.py's strip and loss curves want them as runs: RUNS/warm2400-baseline/ and
# RUNS/warm2400-mmr_fmm-both-skip/ holding model.safetensors + model.json (the checkpoint and its sidecar, renamed).)
set -euo pipefail
cd "$(dirname "$0")/.."
# SIGTERM / SIGINT to the process group (kill -TERM -- -PGID, Ctrl-C): the training in progress finishes its step,
# saves and exits (m2occ train), then this script stops instead of starting the next job; rerun it to continue.
trap 'echo "train_shipped: stopped by SIGTERM; rerun to continue" >&2; exit 143' TERM
trap 'echo "train_shipped: stopped by SIGINT; rerun to continue" >&2; exit 130' INT
DATA=${1:-data-cache/synth2}
RUNS=${2:-runs}
shift $(( $# < 2 ? $# : 2 ))
if [ $# -gt 0 ]; then JOBS=("$@"); else
  JOBS=(baseline=baseline@rvm mmr_fmm-both=mmr_fmm@both mmr-both=mmr@both mmr_fmm-split=mmr_fmm@split
        mmr_fmm-rvm=mmr_fmm@rvm mmr_fmm_multi-both=mmr_fmm_multi@both baseline_rvm-both=baseline_rvm@both)
fi
RESULTS=${RESULTS:-results/synth-small}
STEPS=${STEPS:-600}   # fixed for every job once the first has started (one schedule for every row of a table)
OUTS=$RESULTS/warm$STEPS
M2OCC=.venv/bin/m2occ
PARK=${PARK:-}   # out | in (see the header)
PARKED=$OUTS/parked
MAX_MINUTES=${MAX_MINUTES:-0}
KEEP_EVERY=${KEEP_EVERY:-0}   # > 0: RUN/snapshots/ every that many steps (scripts/mmr_regions.py --over-steps RUN)
WEIGHTS=${WEIGHTS:-}   # 1: a finished job whose RUN has no weights trains again (see the header)
THREADS=${THREADS:-2}
DEVICE=${DEVICE:-cpu}
INIT_SHA=df49418d03815314021d7ba9e57956e65b605907c86e15e1cebfd2862ae2e666
INIT_COMMIT=7b4a348   # the last commit whose model/checkpoints/surroundocc-small is the init
INIT=$RUNS/init/surroundocc-small-1200.safetensors
finished() {  # the run reached its target steps (not stopped early by --max-minutes)
  [ -f "$1/model.json" ] && .venv/bin/python -c "import json,sys; t=json.load(open(sys.argv[1]))['training']; \
sys.exit(0 if t['steps'] >= t['target_steps'] else 1)" "$1/model.json"
}

PARK_FILES=(state.safetensors state.json losses.csv init.json)
state_step() { .venv/bin/python -c "import json,sys; print(json.load(open(sys.argv[1]))['step'])" "$1/state.json"; }
park() {  # NAME RUN: an unfinished run's resumable state into $PARKED/NAME (whole or not at all)
  [ -f "$2/state.json" ] && ! finished "$2" || return 0
  local tmp="$PARKED/.$1.tmp" f
  rm -rf "$tmp"; mkdir -p "$tmp"
  for f in "${PARK_FILES[@]}"; do [ ! -f "$2/$f" ] || cp "$2/$f" "$tmp/"; done
  rm -rf "${PARKED:?}/$1"; mv "$tmp" "$PARKED/$1"
  echo "$1: parked at step $(state_step "$PARKED/$1") in $PARKED/$1"
}
unpark() {  # NAME RUN: a run with no state of its own, or an older one, continues from its parked one
  [ -f "$PARKED/$1/state.json" ] || return 0
  if [ -f "$2/state.json" ] && [ "$(state_step "$2")" -ge "$(state_step "$PARKED/$1")" ]; then return 0; fi
  mkdir -p "$2"; cp "$PARKED/$1"/* "$2/"
  echo "$1: resumed from $PARKED/$1 (step $(state_step "$2"))"
}

if [ "$PARK" = out ] || [ "$PARK" = in ]; then
  for j in "${JOBS[@]}"; do
    name=${j%%=*}
    if [ "$PARK" = out ]; then park "$name" "$RUNS/warm$STEPS-$name"; else unpark "$name" "$RUNS/warm$STEPS-$name"; fi
  done
  exit 0
elif [ -n "$PARK" ]; then echo "PARK must be out or in, got '$PARK'" >&2; exit 2
fi

if [ -z "${AMP:-}" ]; then
  if [ "$DEVICE" = cuda ] || grep -qE 'amx_bf16|avx512_bf16' /proc/cpuinfo; then AMP=bf16; else AMP=off; fi
fi
[ -f "$DATA/infos_val.pkl" ] || $M2OCC synth --n 200 --split val --out "$DATA"
[ -f "$DATA/infos_train.pkl" ] || $M2OCC synth --n 1200 --split train --out "$DATA"

if [ ! -f "$INIT" ]; then  # the init, byte for byte: from the checkpoints folder while it holds it, else from git
  mkdir -p "$(dirname "$INIT")"
  src=model/checkpoints/surroundocc-small
  if [ "$(sha256sum $src.safetensors | cut -d' ' -f1)" = "$INIT_SHA" ]; then
    cp $src.safetensors "$INIT"; cp $src.json "${INIT%.safetensors}.json"
  else
    git show "$INIT_COMMIT:$src.safetensors" > "$INIT"; git show "$INIT_COMMIT:$src.json" > "${INIT%.safetensors}.json"
  fi
  [ "$(sha256sum "$INIT" | cut -d' ' -f1)" = "$INIT_SHA" ] || { echo "init: sha256 mismatch" >&2; exit 1; }
  .venv/bin/python -c "import json,sys; p=sys.argv[1]; d=json.load(open(p)); d['file']=sys.argv[2]; \
json.dump(d, open(p, 'w'), indent=1)" "${INIT%.safetensors}.json" "$(basename "$INIT")"
fi

COMMON=(--config small --data "$DATA" --batch-size 2 --lr 2e-4 --backbone-lr-mult 0.1 --warmup 50 --steps "$STEPS"
        --threads "$THREADS" --amp "$AMP" --device "$DEVICE" --max-minutes "$MAX_MINUTES" --keep-every "$KEEP_EVERY" --no-progress
        --init "$INIT" --fmm-init zero)

job() {  # NAME=VARIANT@RECIPE[+skip]: train, evaluate with the paper protocol, keep the record next to the results
  local name=${1%%=*} spec=${1#*=} extra=()
  if [ "${spec%+skip}" != "$spec" ]; then spec=${spec%+skip}; extra=(--mmr-strip-skip); fi  # MMRConfig.strip_skip
  local variant=${spec%@*} recipe=${spec#*@} run=$RUNS/warm$STEPS-$name dest=$OUTS/$name
  local again=
  if [ -f "$dest/results.json" ] && [ -f "$dest/training.json" ]; then
    { [ -n "$WEIGHTS" ] && ! finished "$run"; } || return 0
    again=1  # evaluated already: only its weights are wanted
  fi
  unpark "$name" "$run"
  finished "$run" || OMP_NUM_THREADS=$THREADS $M2OCC train "${COMMON[@]}" --variant "$variant" --recipe "$recipe" \
    "${extra[@]}" --out "$run"
  finished "$run" || { echo "$name: stopped early; rerun to continue" >&2; return 0; }
  if [ -n "$again" ]; then  # the weights its results were measured on, or measure these
    local want got
    want=$(.venv/bin/python -c "import json,sys; print(json.load(open(sys.argv[1]))['sha256'])" "$dest/results.json")
    got=$(sha256sum "$run/model.safetensors" | cut -d' ' -f1)
    if [ "$got" = "$want" ]; then
      echo "$name: weights reproduced ($run/model.safetensors, sha256 ${got:0:12}, the one $dest/results.json measured)"
      return 0
    fi
    echo "$name: the new weights (sha256 ${got:0:12}) are not the evaluated ones (${want:0:12}): evaluating them" >&2
  fi
  local t0=$SECONDS
  OMP_NUM_THREADS=$THREADS $M2OCC eval --checkpoint "$run/model.safetensors" --data "$DATA" --protocol paper \
    --out "$dest" --no-progress --device "$DEVICE"
  cp "$run/losses.csv" "$dest/losses.csv"
  .venv/bin/python -c "import json,sys; t=json.load(open(sys.argv[1]))['training']; t['eval_wall_time_s']=int(sys.argv[3]); \
json.dump(t, open(sys.argv[2], 'w'), indent=1)" "$run/model.json" "$dest/training.json" "$((SECONDS - t0))"
  rm -rf "${PARKED:?}/$name"
  echo "$name: done ($dest)"
}

for j in "${JOBS[@]}"; do job "$j"; done
# Shipping is a step of its own (it replaces the default model the tests and the service load):
#   .venv/bin/python scripts/ship_models.py runs/warm2400-mmr_fmm-both-skip:m2occ-small \
#     runs/warm2400-baseline:surroundocc-small --default m2occ-small --data data-cache/synth2 --dest STAGE
#   then in STAGE, per model: m2occ export --int8 --checkpoint STAGE/NAME.safetensors --calibration-data DATA and
#   m2occ accuracy --checkpoint STAGE/NAME.safetensors --data DATA --scenes 50; copy STAGE/* into model/checkpoints/
#   .venv/bin/python scripts/report.py results/synth-small data-cache/synth2 runs              # the shipped schedule
#   .venv/bin/python scripts/report.py results/synth-small data-cache/synth2 runs --steps 600  # the one before
