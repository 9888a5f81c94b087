"""What a new maintainer reads stays readable: no function over 80 lines outside tests, and comments that cite
documents in the repository, never an issue number or a document outside it."""

from __future__ import annotations

import ast
import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
MAX_LINES = 80
ISSUE_REF = re.compile(r"\b[Ii]ssues? #?\d+|\bDESIGN §")


def _tracked(*patterns: str) -> list[Path]:
    out = subprocess.run(["git", "ls-files", *patterns], cwd=REPO, capture_output=True, text=True, check=True).stdout
    return [REPO / p for p in out.split() if (REPO / p).is_file()]


def test_no_function_outside_tests_is_longer_than_80_lines():
    long = []
    for path in _tracked("*.py"):
        rel = path.relative_to(REPO).as_posix()
        if rel.startswith("tests/") or rel.endswith(("_pb2.py", "_pb2_grpc.py")):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_LINES:
                    long.append(f"{rel}:{node.lineno} {node.name} ({n} lines)")
    assert not long, long


def test_code_cites_no_issue_numbers_and_no_outside_design_document():
    hits = []
    for path in _tracked("*.py", "*.sh", "*.toml", "*.cjs", "*.json5", "*.yaml", "*.yml", "deploy/Dockerfile"):
        for i, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            if ISSUE_REF.search(line):
                hits.append(f"{path.relative_to(REPO)}:{i}: {line.strip()[:100]}")
    assert not hits, hits[:10]
