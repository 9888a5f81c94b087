"""tests/bench/as_avx2.py: AVX-512 hidden from a process's libraries, its own SIGSEGV handlers kept."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from m2occ.model.inference.capabilities import cpu_flags
from tests.bench import as_avx2

FEATURES = ("from numpy._core._multiarray_umath import __cpu_features__ as f; "
            "print(f['AVX2'], f['AVX512F'], f['AVX512_SKX'])")


@pytest.fixture(scope="module")
def lib(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if "avx512f" not in cpu_flags():
        pytest.skip("this CPU has no AVX-512 to hide")
    try:
        return as_avx2.build(tmp_path_factory.mktemp("as_avx2"))
    except as_avx2.Unsupported as e:
        pytest.skip(str(e))


def run(code: str, env: dict[str, str] | None, *flags: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *flags, "-c", code], env=env, capture_output=True, text=True, timeout=120)


def test_numpy_sees_avx2_but_no_avx512_under_it_and_both_without(lib: Path) -> None:
    assert run(FEATURES, None).stdout.split() == ["True", "True", "True"]
    assert run(FEATURES, as_avx2.environment(lib)).stdout.split() == ["True", "False", "False"]


def test_torch_dispatches_its_avx2_kernels_under_it(lib: Path) -> None:
    out = run("import torch; print(torch.backends.cpu.get_cpu_capability())", as_avx2.environment(lib))
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "AVX2"


def test_a_real_segfault_still_reaches_the_programs_own_handler(lib: Path) -> None:
    # Python's faulthandler installs its SIGSEGV handler after the library did; a fault that is not CPUID goes to it
    out = run("import ctypes; ctypes.string_at(0)", as_avx2.environment(lib), "-X", "faulthandler")
    assert out.returncode == -11
    assert "Fatal Python error: Segmentation fault" in out.stderr


def test_a_forked_and_exec_d_child_is_hidden_too(lib: Path) -> None:
    code = f"import subprocess, sys; subprocess.run([sys.executable, '-c', {FEATURES!r}])"
    assert run(code, as_avx2.environment(lib)).stdout.split() == ["True", "False", "False"]
