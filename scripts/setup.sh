#!/usr/bin/env bash
# Install M²-Occ Serve into ./.venv (idempotent). Everything a fresh machine needs is installed here.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
# System packages: Debian's chromium for the monitor's headless-browser test (root on CI; skipped if present).
if ! command -v chromium >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  # not fatal: without it the browser test is skipped with its reason, everything else still runs
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; } ||
    echo "setup: could not install chromium; the monitor's browser test will be skipped" >&2
fi
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
# The wire-format package and the client SDK are distributions of their own (the SDK never pulls torch).
.venv/bin/python -m pip install -q -e ./proto -e ./clients/python -e ./clients/monitor -e ".[test]"
# A stock Triton client for the Open Inference Protocol tests, in its own environment: tritonclient pins a
# protobuf older than ours, as a user's client would run beside (not inside) the service.
if [ ! -x .venv-oip/bin/python ]; then
  "$PY" -m venv .venv-oip
fi
.venv-oip/bin/python -m pip install -q --upgrade pip
.venv-oip/bin/python -m pip install -q "tritonclient[http,grpc]==2.73.0" "numpy==2.4.6"
