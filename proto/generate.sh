#!/usr/bin/env bash
# Regenerate the committed Python code from the .proto files (tests/unit/test_codec_proto.py fails when it is stale):
# m2occ/proto/v1/occupancy.proto (our API) and m2occ/proto/oip/grpc_predict_v2.proto (the Open Inference Protocol v2).
set -euo pipefail
cd "$(dirname "$0")"
PY=${PYTHON:-../.venv/bin/python}
for f in m2occ/proto/v1/occupancy.proto m2occ/proto/oip/grpc_predict_v2.proto; do
  "$PY" -m grpc_tools.protoc -I . --python_out=. --pyi_out=. --grpc_python_out=. "$f"
done
