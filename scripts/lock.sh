#!/usr/bin/env bash
# Write requirements.lock anew from a fresh resolution of the ranges in the project's pyproject.toml files: a new
# environment, the five distributions installed without the old lock, then every installed version frozen.
# Run it after changing a range; commit the new lock with the change (scripts/check_lock.py checks the pair).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$PY" -m venv "$tmp/venv"
"$tmp/venv/bin/python" -m pip install -q --upgrade pip
"$tmp/venv/bin/python" -m pip install -q ./proto ./common ./clients/python ./clients/monitor ".[test]"
{
  echo "# The exact versions scripts/setup.sh and deploy/Dockerfile install (pip constraints), written by scripts/lock.sh."
  echo "# pyproject.toml files state the compatible ranges; scripts/check_lock.py (run by the tests) checks this file meets them."
  "$tmp/venv/bin/python" -m pip freeze --exclude-editable | grep -v '^m2occ'
} > requirements.lock
echo "wrote requirements.lock ($(grep -c '==' requirements.lock) packages)"
