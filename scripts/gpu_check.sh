#!/usr/bin/env bash
# The GPU check (issue 13): the paper config's AMP training steps and its Table IV latency/memory, as JSON.
# Usage: bash scripts/gpu_check.sh [OUT_JSON]      (sized for under 10 minutes on one H100)
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-.venv/bin/python}
[ -x "$PY" ] || PY=python3
exec "$PY" scripts/gpu_check.py --config paper --device cuda --amp bf16 --out "${1:-gpu_check.json}"
