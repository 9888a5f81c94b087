"""How records name the files they were made from: never by a machine's absolute path.

A record (a checkpoint's sidecar, a training record, an evaluation's results, a scoring index) names each input by
its sha256 where it has one, and by ``recorded_path``: the path relative to the repository when the file is in it
(``model/checkpoints/m2occ-small.safetensors``), else relative to the working folder the command ran in
(``runs/warm2400-baseline/model.safetensors``, ``synth2``: a training workspace's own layout), else its last two
components. Either way the record reads the same on every machine, and a clone leaks nobody's home folder.
"""

from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def recorded_path(path: str | os.PathLike[str]) -> str:
    """``path`` as a record names it (the module docstring): relative, POSIX separators, never absolute."""
    p = Path(path).resolve()
    for base in (REPO, Path.cwd().resolve()):
        try:
            return p.relative_to(base).as_posix() or "."
        except ValueError:
            continue
    return "/".join(p.parts[-2:]) if len(p.parts) > 2 else p.name
