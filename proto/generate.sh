#!/usr/bin/env bash
# Regenerate the committed Python code from occupancy.proto (tests/unit/test_proto.py fails when it is stale).
set -euo pipefail
cd "$(dirname "$0")"
PY=${PYTHON:-../.venv/bin/python}
"$PY" -m grpc_tools.protoc -I . --python_out=. --pyi_out=. --grpc_python_out=. m2occ/v1/occupancy.proto
