#!/usr/bin/env bash
# Set up a fresh machine (scripts/setup.sh) and run the linter, the import contracts and the whole test suite.
# Exit non-zero on any failure; pytest's "no tests collected" (5) also counts as a failure.
#
# Without arguments the suite runs as two pytest processes, tests/integration then tests/unit: the
# integration tests leave gRPC, Zenoh, torch.distributed and OpenTelemetry threads in their process, and the
# unit tests load OpenVINO and ONNX Runtime in theirs; a deployed process never holds all of them at once, so
# the suite does not either. With arguments, one pytest process runs exactly those.
#
# A pytest process that dies by a signal has printed its Python stacks (pytest's faulthandler, on stderr)
# where the signal reached a handler; where the kernel wrote a core file, this script prints the native stack
# of the crashing thread (gdb) as well: a crash in a native worker thread shows up only there.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/ruff check model service clients tests proto common scripts deploy
# The lock pins every dependency within the ranges the pyproject.toml files state.
.venv/bin/python scripts/check_lock.py
# The layer contracts of docs/architecture.md (what may import what), from pyproject.toml [tool.importlinter].
.venv/bin/lint-imports

crash_report() {  # $1: the signal number
  echo "pytest died by signal $1"
  local core
  for core in core /tmp/pytest-of-"$(id -un)"/pytest-current/*/core; do
    if [ -s "$core" ] && command -v gdb >/dev/null; then
      echo "the native stack of the crashing thread ($core):"
      # the native frames, the fault (si_code 128: a wild pointer), the threads, then the Python frames (python-gdb)
      gdb -batch -nx -iex "add-auto-load-safe-path /" -ex "bt 10" -ex "p \$_siginfo.si_code" \
        -ex "p \$_siginfo._sifields._sigfault.si_addr" -ex "info threads" -ex "py-bt" .venv/bin/python "$core" \
        2>/dev/null | grep -v "^\[New LWP" | head -n 110
    fi
    rm -f "$core"
  done
}

run_pytest() {
  rm -f core
  local rc=0
  .venv/bin/pytest "$@" || rc=$?
  if [ "$rc" -gt 128 ]; then
    crash_report "$((rc - 128))"
  fi
  if [ "$rc" -eq 5 ]; then
    echo "pytest collected no tests: failing" >&2
    rc=1
  fi
  return "$rc"
}

# A native crash writes a core file (where the kernel's core_pattern lets it) for crash_report.
ulimit -c unlimited 2>/dev/null || true
if [ "$#" -gt 0 ]; then
  run_pytest "$@"
  exit $?
fi
rc=0
run_pytest tests/integration || rc=$?
run_pytest tests/unit || { r=$?; [ "$rc" -ne 0 ] || rc=$r; }
exit "$rc"
