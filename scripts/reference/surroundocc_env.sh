#!/usr/bin/env bash
# Build SurroundOcc's reference stack (the oracle of docs/fidelity.md) in an environment of its own.
#
# It lives in ./.venv-surroundocc (override with SURROUNDOCC_ENV=DIR), never in the project's .venv: nothing of
# mmcv / mmdet becomes a dependency of the service, the SDK or the image. Idempotent: a finished step is skipped.
#
# What it takes here (2-core AMD EPYC, Debian 12, Python 3.11): torch 2.1.2 + torchvision 0.16.2 CPU wheels from
# PyPI (~2 min), then mmcv-full 1.7.2 built from source against that torch with its CPU ops (~22 min at
# MAX_JOBS=2; mmcv-full publishes no wheel for this torch on PyPI), then mmdet 2.28.2 without its deps (its
# network code needs only mmcv, numpy, pycocotools is not touched). mmdet3d is not installed: the oracle builds
# the network from `surroundocc/modules` and `surroundocc/dense_heads` without the plugin's dataset and detector
# packages (see scripts/reference/surroundocc_oracle.py).
#
# The pins, and why:
#   torch==2.1.2, torchvision==0.16.2  the newest torch mmcv-full 1.7.2's C++ sources compile against on py3.11
#   numpy<2                            torch 2.1 and mmcv 1.7 were built against the numpy 1 ABI
#   setuptools<70                      mmcv-full 1.7.2's setup.py uses pkg_resources / distutils paths removed later
#   yapf==0.40.1                       mmcv 1.x Config.pretty_text calls FormatCode(verify=...) removed in 0.40.2
#   opencv-python-headless<4.9         the last opencv wheels with numpy 1 as their build ABI
set -euo pipefail
cd "$(dirname "$0")/../.."
PY=${PYTHON:-python3.11}
ENV=${SURROUNDOCC_ENV:-.venv-surroundocc}
if [ ! -x "$ENV/bin/python" ]; then
  "$PY" -m venv "$ENV"
fi
P="$ENV/bin/python"
"$P" -m pip install -q --upgrade "pip<25"
"$P" -m pip install -q --index-url https://download.pytorch.org/whl/cpu "torch==2.1.2" "torchvision==0.16.2" 2>/dev/null \
  || "$P" -m pip install -q "torch==2.1.2" "torchvision==0.16.2"
"$P" -m pip install -q "numpy<2" "setuptools<70" wheel addict "yapf==0.40.1" "opencv-python-headless<4.9" \
  pyyaml packaging termcolor six "safetensors==0.4.5" "Pillow<11" "ninja" "matplotlib<3.9"
if ! "$P" -c "import mmcv.ops; mmcv.ops.ModulatedDeformConv2dPack" 2>/dev/null; then
  echo "surroundocc_env: building mmcv-full 1.7.2 with its CPU ops (about 22 min on 2 cores)" >&2
  MMCV_WITH_OPS=1 FORCE_CUDA=0 MAX_JOBS=${MAX_JOBS:-2} "$P" -m pip install --no-build-isolation --no-cache-dir \
    "mmcv-full==1.7.2"
fi
"$P" -m pip install -q --no-deps "mmdet==2.28.2"
"$P" -m pip install -q "scipy<1.14" "terminaltables" "pycocotools" || true
"$P" -c "import torch, mmcv, mmdet, mmcv.ops; print('surroundocc_env: torch', torch.__version__, 'mmcv', mmcv.__version__, 'mmdet', mmdet.__version__, 'ops ok')"
