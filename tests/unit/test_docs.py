"""The README and docs/ name only what exists: repository paths, m2occ modules and their attributes, registered
commands. The README's commands table lists exactly the registered commands, and it reads as a user's page."""

from __future__ import annotations

import importlib
import re
import subprocess
from importlib.metadata import entry_points
from pathlib import Path

import pytest

from m2occ.cli import COMMANDS

REPO = Path(__file__).resolve().parents[2]
DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
TOP = ("model", "service", "proto", "common", "clients", "deploy", "tests", "scripts", "results", "docs", "demo")
PATH = re.compile(rf"(?<![\w./-])(?:{'|'.join(TOP)})/[\w./-]*[\w/]")
FILES = re.compile(r"(?<![\w./-])(?:LICENSE|NOTICE|pyproject\.toml|requirements\.lock|\.ci/run)\b")
MODULE = re.compile(r"(?<![\w./-])m2occ(?:\.[A-Za-z_]\w*)+")
# names under m2occ. that are not Python modules: the protobuf package and its messages (m2occ.v1.PredictRequest),
# Foxglove schema names, entry-point groups, and span attributes
NOT_MODULES = ("m2occ.v1", "m2occ.Views", "m2occ.commands", "m2occ.settings", "m2occ.remote", "m2occ.runtime",
               "m2occ.views", "m2occ.precision", "m2occ.vehicle", "m2occ.request", "m2occ.onnx")  # ... and a file name
CODE = re.compile(r"```.*?```|`[^`\n]+`", re.S)
COMMAND = re.compile(r"(?:^|(?<=[\s/`(]))m2occ ([a-z][a-z0-9-]*)", re.M)


def _ignored(rel: str) -> bool:
    """A path the repository's .gitignore declares as generated (a certificate folder, a run's output)."""
    return any(subprocess.run(["git", "check-ignore", "-q", "--no-index", p], cwd=REPO).returncode == 0
               for p in (rel, rel + "/"))  # a folder pattern (certs/) matches only with the slash


def _resolves(name: str) -> bool:
    """``name`` is an importable module, or a module followed by attributes it has."""
    parts = name.split(".")
    for i in range(len(parts), 1, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ModuleNotFoundError:
            continue
        for attr in parts[i:]:
            if not hasattr(obj, attr):
                return False
            obj = getattr(obj, attr)
        return True
    return False


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: str(p.relative_to(REPO)))
def test_every_path_a_doc_names_exists(doc):
    text = doc.read_text()
    # a path that goes on as a pattern (warm<STEPS>/, {baseline,mmr_fmm}, *.json) is checked up to its last folder
    named = {m.group(0) if text[m.end():m.end() + 1] not in "<{*" else m.group(0).rsplit("/", 1)[0]
             for m in PATH.finditer(text)} | set(FILES.findall(text))
    named |= {m for m in re.findall(r"\]\(([^)#\s]+)", text) if not m.startswith(("http://", "https://"))}
    missing = []
    for rel in sorted(named):
        rel = rel.rstrip("/.")
        if (REPO / rel).exists() or (doc.parent / rel).exists() or _ignored(rel):
            continue
        missing.append(rel)
    assert not missing, f"{doc.name} names paths that do not exist: {missing}"


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: str(p.relative_to(REPO)))
def test_every_module_a_doc_names_imports(doc):
    names = {m for m in MODULE.findall(doc.read_text()) if not m.startswith(NOT_MODULES)}
    assert names, "a doc that names no module: the pattern is wrong"
    missing = sorted(n for n in names if not _resolves(n))
    assert not missing, f"{doc.name} names modules or attributes that do not exist: {missing}"


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: str(p.relative_to(REPO)))
def test_every_command_a_doc_names_is_registered(doc):
    registered = {ep.name for ep in entry_points(group=COMMANDS)}
    used = {c for span in CODE.findall(doc.read_text()) for c in COMMAND.findall(span)}
    assert not used - registered, f"{doc.name} names commands that do not exist: {sorted(used - registered)}"


def test_the_readme_commands_table_is_the_registered_commands():
    text = (REPO / "README.md").read_text()
    section = text.split("## Commands", 1)[1].split("\n## ", 1)[0]
    table = set(re.findall(r"^\| `m2occ ([a-z][a-z0-9-]*)` \|", section, re.M))
    assert table == {ep.name for ep in entry_points(group=COMMANDS)}


def test_the_readme_is_a_users_page():
    text = (REPO / "README.md").read_text()
    assert len(text.splitlines()) <= 200
    for said in (r"\bissues? #?\d+", r"\bthis machine\b", r"\bhere\b", r"\.\./shared"):
        assert not re.search(said, text, re.I), said


def test_docs_and_results_cite_no_issue_and_no_outside_document():
    files = subprocess.run(["git", "ls-files", "docs", "results", "README.md"], cwd=REPO, capture_output=True,
                           text=True).stdout.split()
    cited = [f for f in files if f.endswith(".md") and not (REPO / f).is_symlink()
             and (re.search(r"\bissues? #?\d+", text := (REPO / f).read_text(), re.I)
                  or re.search(r"\bDESIGN\b|\.\./shared|docs/design\.md", text))]
    assert not cited, cited
