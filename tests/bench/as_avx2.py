"""Run a command as an AVX2-only CPU would: AVX-512 hidden from every library of its processes (``hide_avx512.c``).

A speed target for AVX2 CPUs (Zen 1-3, Haswell-Skylake client) measured on an AVX-512 machine at hand: the C
library, preloaded, answers each CPUID instruction with the AVX-512, AVX512-BF16/FP16 and AMX bits cleared (Linux's
CPUID faulting), so oneDNN, MKL, ONNX Runtime's MLAS, OpenVINO, numpy and torch's ATen all pick the AVX2 kernels an
AVX2 CPU runs. It is the same code an AVX2 CPU runs on this core's AVX2 units, not that CPU's cache and memory:
a proxy, to be confirmed on the CPU itself where one is at hand. /proc/cpuinfo still lists AVX-512, so the command
should use its own cache folders (auto's choice is keyed on /proc/cpuinfo's flags).

    .venv/bin/python -m tests.bench.as_avx2 [--check] -- COMMAND [ARG...]

e.g. auto's timing on an AVX2 view of this CPU (a fresh cache holding only the exported graphs):

    .venv/bin/python -m tests.bench.as_avx2 -- .venv/bin/python -m tests.bench.bench_paper \\
        --checkpoint converted.safetensors --cache CACHE_AVX2

``--check`` prints what numpy and torch see with and without it. Needs a C compiler (cc) and a CPU whose
/proc/cpuinfo lists ``cpuid_fault`` (Intel since Ivy Bridge, KVM guests of those); exit 2 with the reason otherwise.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from m2occ.model.inference.capabilities import cpu_flags  # torch-free: this wrapper stays small while COMMAND runs

SOURCE = Path(__file__).with_name("hide_avx512.c")
PROBE = ("from numpy._core._multiarray_umath import __cpu_features__ as f; import torch; "
         "print('numpy AVX2', f['AVX2'], 'AVX512F', f['AVX512F'], '| torch', torch.backends.cpu.get_cpu_capability())")


class Unsupported(Exception):
    """This machine cannot hide AVX-512 (no compiler, no CPUID faulting); the message says which."""


def build(folder: Path) -> Path:
    """Compile hide_avx512.c into ``folder``/hide_avx512.so; Unsupported where this machine cannot use it."""
    if "cpuid_fault" not in cpu_flags():
        raise Unsupported("this CPU (or its hypervisor) has no CPUID faulting: /proc/cpuinfo lists no cpuid_fault")
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        raise Unsupported("no C compiler (cc); scripts/setup.sh installs gcc")
    lib = folder / "hide_avx512.so"
    subprocess.run([cc, "-O2", "-shared", "-fPIC", "-o", str(lib), str(SOURCE), "-ldl"], check=True)
    return lib


def environment(lib: Path) -> dict[str, str]:
    """This process's environment with the library preloaded, ahead of any preload already set."""
    env = dict(os.environ)
    env["LD_PRELOAD"] = " ".join(p for p in (str(lib), env.get("LD_PRELOAD", "")) if p)
    return env


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="print what numpy and torch see, with and without")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="the command (after --)")
    args = ap.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command and not args.check:
        ap.error("give a command after --, or --check")
    if "avx512f" not in cpu_flags():
        print("as_avx2: this CPU has no AVX-512 to hide; running the command as it is", file=sys.stderr)
    with tempfile.TemporaryDirectory(prefix="as_avx2-") as tmp:
        try:
            lib = build(Path(tmp))
        except Unsupported as e:
            print(f"as_avx2: {e}", file=sys.stderr)
            return 2
        if args.check:
            for label, env in (("as it is:", None), ("AVX2 only:", environment(lib))):
                out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
                print(label, out.stdout.strip())
        if not command:
            return 0
        return subprocess.run(command, env=environment(lib)).returncode


if __name__ == "__main__":
    sys.exit(main())
