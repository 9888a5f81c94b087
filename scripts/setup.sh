#!/usr/bin/env bash
# Install M²-Occ Serve into ./.venv (idempotent). Everything a fresh machine needs is installed here.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
# The wire-format package and the client SDK are distributions of their own (the SDK never pulls torch).
.venv/bin/python -m pip install -q -e ./proto -e ./clients/python -e ".[test]"
