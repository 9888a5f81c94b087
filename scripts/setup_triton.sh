#!/usr/bin/env bash
# The Triton side of tests/bench/bench_triton.py: .venv-triton with NVIDIA's PyTriton (tritonserver with its
# Python backend, bundled) and ONNX Runtime. Made with /usr/bin/python3.11 because PyTriton's Python-backend
# stub links Debian's libpython3.11 (apt-get installs it where it is missing). Not needed by the service or CI.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x /usr/bin/python3.11 ] || ! ls /usr/lib/x86_64-linux-gnu/libpython3.11.so.1.0 >/dev/null 2>&1; then
  apt-get update -qq && apt-get install -y -qq python3.11 python3.11-venv libpython3.11
fi
[ -x .venv-triton/bin/python ] || /usr/bin/python3.11 -m venv .venv-triton
.venv-triton/bin/python -m pip install -q "nvidia-pytriton==0.7.0" "onnxruntime==1.32.0" "numpy==1.26.4"
