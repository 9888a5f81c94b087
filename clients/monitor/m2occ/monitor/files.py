"""The monitor package's one way to write a file: whole or not at all.

``atomic_write_text`` writes beside the target, flushes it to disk and renames it over the target, so a reader (a
router reading its config, Prometheus its rules) sees the old file or the new one, never a torn one. The service
and the model have their own (``m2occ.model.data.atomic``): the monitor package installs without them.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def atomic_write_text(path: Path, text: str) -> None:
    """Replace ``path`` with ``text`` atomically, keeping the file's permissions when it exists (0644 when new)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = path.stat().st_mode & 0o777 if path.exists() else 0o644
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
