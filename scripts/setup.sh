#!/usr/bin/env bash
# Install M²-Occ Serve into ./.venv (idempotent). Everything a fresh machine needs is installed here.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
# System packages (root on CI; skipped when present): Debian's chromium for the monitor's headless-browser test,
# prometheus (promtool) and prometheus-alertmanager for the alert rules' tests and the alerting end to end,
# gdb for scripts/test.sh's native stack of a crash, haproxy for the failover test behind deploy/haproxy/haproxy.cfg,
# gcc for tests/bench/as_avx2.py (AVX-512 hidden: the AVX2 speed bench on an AVX-512 machine), g++ for ONNX Runtime's
# kernels of ours (scripts/build_ort_ops.sh).
NEED=()
command -v gdb >/dev/null 2>&1 || NEED+=(gdb)
command -v chromium >/dev/null 2>&1 || NEED+=(chromium)
command -v promtool >/dev/null 2>&1 || NEED+=(prometheus)
command -v prometheus-alertmanager >/dev/null 2>&1 || NEED+=(prometheus-alertmanager)
command -v haproxy >/dev/null 2>&1 || NEED+=(haproxy)
command -v cc >/dev/null 2>&1 || NEED+=(gcc)
command -v g++ >/dev/null 2>&1 || NEED+=(g++)
if [ ${#NEED[@]} -gt 0 ] && command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  # not fatal: without them the tests that need them are skipped with their reason, everything else still runs
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${NEED[@]}" \
      >/dev/null; } || echo "setup: could not install ${NEED[*]}; the tests that need them will be skipped" >&2
fi
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
# The project's five distributions, all under the one import root m2occ (docs/architecture.md): the wire contract,
# the torch-free shared parts, the SDK and the monitor (neither pulls torch), and the model + service. The exact
# versions come from requirements.lock (pip constraints), so a fresh set-up installs what CI tested.
.venv/bin/python -m pip install -q -c requirements.lock \
  -e ./proto -e ./common -e ./clients/python -e ./clients/monitor -e ".[test]"
# Our kernels ONNX Runtime serves the paper network's DCNv2, 3-D and wide 3x3 convolutions with
# (m2occ.model.inference.ort_ops); without them ONNX Runtime runs its own ops, the same results, slower.
bash scripts/build_ort_ops.sh || echo "setup: the ONNX Runtime custom ops did not build; ONNX Runtime's own ops serve" >&2
# A stock Triton client for the Open Inference Protocol tests, in its own environment: tritonclient pins a
# protobuf older than ours, as a user's client would run beside (not inside) the service.
if [ ! -x .venv-oip/bin/python ]; then
  "$PY" -m venv .venv-oip
fi
.venv-oip/bin/python -m pip install -q --upgrade pip
.venv-oip/bin/python -m pip install -q "tritonclient[http,grpc]==2.73.0" "numpy==2.4.6"
# Stock JavaScript readers of our Foxglove output (@mcap/core, @foxglove/ws-protocol's client), in their own folder:
# the versions package.json pins, as a user's viewer would have them (tests/node; the tests skip without node).
if command -v npm >/dev/null 2>&1 && [ ! -f tests/node/node_modules/.package-lock.json ]; then
  (cd tests/node && npm ci --no-audit --no-fund --loglevel=error >/dev/null) \
    || echo "setup: npm install in tests/node failed; the node checks will be skipped" >&2
fi
