"""What the project's distributions install: one import root, packages that match the folders, a lock that meets
the ranges, an SDK without torch."""

from __future__ import annotations

import importlib
import re
import subprocess
import sys
import sysconfig
import tomllib
from importlib.metadata import Distribution, PackageNotFoundError, requires
from pathlib import Path

from packaging.requirements import Requirement

REPO = Path(__file__).resolve().parents[2]
DISTRIBUTIONS = ("m2occ-proto", "m2occ-common", "m2occ-client", "m2occ-monitor", "m2occ")


def _top_level(entry: str) -> str | None:
    """The import name a path inside site-packages (or a source root) gives, or None for metadata and helpers."""
    first = entry.split("/", 1)[0]
    if first.endswith((".dist-info", ".data", ".pth")) or first in ("..", "__pycache__") or first.startswith("__editable__"):
        return None  # metadata, and setuptools' editable-install hooks (what makes the packages below importable)
    name = first.removesuffix(".py")
    return name if re.fullmatch(r"[A-Za-z_]\w*", name) and (first.endswith(".py") or "/" in entry) else None


def importable_names(dist_name: str) -> set[str]:
    """The top-level import names one installed distribution provides, from its RECORD: the files it put into
    site-packages, and for an editable install what its hooks map (the finder's packages, the .pth paths' contents)."""
    # the installed record in site-packages (the tests run with the repository root on the path, whose *.egg-info
    # lists the source tree, not what is installed)
    dist = next(iter(Distribution.discover(name=dist_name, path=[sysconfig.get_paths()["purelib"]])))
    names: set[str] = set()
    for f in dist.files or []:
        path = str(f)
        if (top := _top_level(path)) is not None:
            names.add(top)
        elif re.fullmatch(r"__editable___.*_finder\.py", path):
            finder = importlib.import_module(path.removesuffix(".py"))
            names |= {k.split(".")[0] for k in finder.MAPPING} | {k.split(".")[0] for k in finder.NAMESPACES}
        elif path.endswith(".pth"):
            for line in Path(f.locate()).read_text().splitlines():
                root = Path(line.strip())
                if line.strip() and not line.startswith(("import ", "#")) and root.is_dir():
                    names |= {n for p in root.iterdir() if (n := _top_level(p.name + ("/" if p.is_dir() else ""))) and
                              (p.suffix == ".py" or any(p.glob("**/*.py")))}
    return names


def test_the_distributions_install_one_import_root():
    found = {d: sorted(importable_names(d)) for d in DISTRIBUTIONS}
    print("\ntop-level import names installed:", found)
    assert all(names == ["m2occ"] for names in found.values()), found


def test_m2occ_is_a_namespace_every_part_shares(tmp_path):
    """In a fresh interpreter outside the work tree (pytest puts the repository root on the path, where the folders
    model/ and service/ would import as themselves): every part under m2occ, none of the old names."""
    code = """
import importlib, importlib.util, m2occ
assert getattr(m2occ, "__file__", None) is None, m2occ.__file__  # no m2occ/__init__.py in any distribution
for sub in ("proto", "cli", "viz", "fleet", "client", "monitor", "model", "service"):
    importlib.import_module("m2occ." + sub)
print(sorted(n for n in ("model", "service", "m2occ_client", "m2occ_monitor") if importlib.util.find_spec(n)))
"""
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "[]", out.stdout + out.stderr


def test_every_package_folder_is_listed_in_pyproject():
    setuptools = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    folders = {f"m2occ.{'.'.join(p.parent.relative_to(REPO).parts)}"
               for top in ("model", "service") for p in (REPO / top).rglob("__init__.py")}
    assert set(setuptools["packages"]) == folders
    assert setuptools["package-dir"] == {"m2occ.model": "model", "m2occ.service": "service"}


def _closure(name: str, extras: frozenset[str] = frozenset()) -> set[str]:
    """Every distribution ``name`` (with ``extras``) pulls in when installed, itself included."""
    seen: set[str] = set()
    todo = [(name, extras)]
    while todo:
        dist, ext = todo.pop()
        key = dist.lower().replace("_", "-")
        if key in seen:
            continue
        seen.add(key)
        try:
            reqs = requires(dist) or []
        except PackageNotFoundError:
            continue
        for r in map(Requirement, reqs):
            env = [{"extra": e} for e in ext] or [{"extra": ""}]
            if r.marker is None or any(r.marker.evaluate(e) for e in env):
                todo.append((r.name, frozenset(r.extras)))
    return seen


def test_the_sdk_and_the_monitor_install_without_torch():
    for dist, extras in (("m2occ-client", frozenset({"foxglove", "tracing"})), ("m2occ-monitor", frozenset())):
        pulled = _closure(dist, extras)
        assert "m2occ-proto" in pulled and "torch" not in pulled and "m2occ" not in pulled, (dist, sorted(pulled))


def test_the_lock_meets_the_ranges(tmp_path):
    ok = subprocess.run([sys.executable, str(REPO / "scripts" / "check_lock.py")], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    lock = (REPO / "requirements.lock").read_text()
    assert re.search(r"^torch==", lock, re.M) and re.search(r"^fastapi==", lock, re.M)
    # the check can fail: a pin outside its range, a package missing, a line that is not a pin
    for bad, said in ((re.sub(r"^fastapi==.*$", "fastapi==0.1.0", lock, flags=re.M), "fastapi"),
                      (re.sub(r"^zstandard==.*\n", "", lock, flags=re.M), "zstandard"),
                      (lock + "numpy>=1\n", "not an exact pin")):
        (tmp_path / "bad.lock").write_text(bad)
        out = subprocess.run([sys.executable, str(REPO / "scripts" / "check_lock.py"), "--lock", str(tmp_path / "bad.lock")],
                             capture_output=True, text=True)
        assert out.returncode == 1 and said in out.stderr, (said, out.stderr)


def test_setup_and_the_image_install_from_the_lock():
    setup = (REPO / "scripts" / "setup.sh").read_text()
    assert re.search(r"pip install -q -c requirements.lock \\\n\s+-e ./proto -e ./common", setup)
    dockerfile = (REPO / "deploy" / "Dockerfile").read_text()
    assert dockerfile.count("-c /opt/requirements.lock") == 2  # torch from its index, then the wheels
    for rel in ("pyproject.toml", "proto/pyproject.toml", "common/pyproject.toml", "clients/python/pyproject.toml",
                "clients/monitor/pyproject.toml"):
        deps = tomllib.loads((REPO / rel).read_text())["project"]["dependencies"]
        exact = [d for d in deps if "==" in d and not d.startswith("m2occ")]
        assert not exact, (rel, exact)  # ranges in the metadata; the exact set is the lock's
