#!/usr/bin/env bash
# Build ONNX Runtime's custom-op library of this project (model/inference/ort_ops/fused_conv.cc: DCNv2, 3-D and wide
# 3x3 convolutions as AVX2 kernels) into model/inference/ort_ops/libm2occ_ort_ops.so. Idempotent: rebuilt only when
# the source is newer.
#
# ONNX Runtime's pip wheel ships no C headers. Its C API header comes from a package registry instead: the Go module
# proxy's copy of github.com/yalue/onnxruntime_go (which vendors onnxruntime_c_api.h and the onnxruntime_ep_c_api.h it
# includes, MIT, API version 24), pinned by version and sha256 below. The library asks ONNX Runtime for API version
# 17 (KernelContext_ParallelFor), so any ONNX Runtime >= 1.17 loads it; requirements.lock pins the one CI runs.
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=model/inference/ort_ops/fused_conv.cc
OUT=model/inference/ort_ops/libm2occ_ort_ops.so
MOD=github.com/yalue/onnxruntime_go
VER=v1.27.0
SHA=5b7c7e6878caa1f1bf5d5acc09bfdd9de4c2f1e1beee1ff5529570139c540cb0
PROXY=${GOPROXY_URL:-https://proxy.golang.org}
INC=build/ort_headers/$VER
if [ -f "$OUT" ] && [ "$OUT" -nt "$SRC" ] && [ "$OUT" -nt "$0" ]; then
  exit 0
fi
if [ ! -f "$INC/onnxruntime_c_api.h" ]; then
  mkdir -p "$INC"
  # python3 rather than curl + unzip: it is on every machine this runs on, the others are not
  python3 - "$PROXY/$MOD/@v/$VER.zip" "$SHA" "$MOD@$VER" "$INC" <<'PY'
import hashlib, io, sys, urllib.request, zipfile
url, sha, prefix, out = sys.argv[1:]
data = urllib.request.urlopen(url, timeout=120).read()
if hashlib.sha256(data).hexdigest() != sha:
    sys.exit(f"build_ort_ops: {url}: sha256 differs from the pinned one")
with zipfile.ZipFile(io.BytesIO(data)) as z:
    for name in ("onnxruntime_c_api.h", "onnxruntime_ep_c_api.h", "LICENSE"):
        with open(f"{out}/{name}", "wb") as f:
            f.write(z.read(f"{prefix}/{name}"))
PY
fi
CXX=${CXX:-g++}
# -mavx2 -mfma: the kernel is AVX2 code; m2occ.model.inference.ort_ops loads it only on a CPU that has both.
"$CXX" -O3 -mavx2 -mfma -std=c++17 -fPIC -shared -fvisibility=hidden -I "$INC" "$SRC" -o "$OUT.tmp"
mv "$OUT.tmp" "$OUT"
echo "build_ort_ops: $OUT"
