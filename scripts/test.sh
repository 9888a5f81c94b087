#!/usr/bin/env bash
# Set up a fresh machine (scripts/setup.sh) and run the linter, the import contracts and the whole test suite.
# Exit non-zero on any failure; pytest's "no tests collected" (5) also counts as a failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/ruff check model service clients tests proto scripts deploy
# The layer contracts of docs/architecture.md (what may import what), from pyproject.toml [tool.importlinter].
.venv/bin/lint-imports
set +e
.venv/bin/pytest "$@"
rc=$?
set -e
if [ "$rc" -gt 128 ] && [ -s .pytest-crash.log ]; then
  echo "pytest died by signal $((rc - 128)); the Python stacks at the crash (tests/conftest.py):"
  tail -n 120 .pytest-crash.log
fi
if [ "$rc" -eq 5 ]; then
  echo "pytest collected no tests: failing" >&2
  exit 1
fi
exit "$rc"
