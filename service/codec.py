"""Voxel-grid encodings for replies. The implementation is ``m2occ.codec`` (the wire-format package the
client SDK shares, so both ends use the very same code); this module adds timing for the reply."""

from __future__ import annotations

import time

import numpy as np
from m2occ.codec import ENCODINGS, CodecError, decode, encode

__all__ = ["ENCODINGS", "CodecError", "decode", "encode", "encode_timed"]


def encode_timed(grid: np.ndarray, encoding: str) -> tuple[bytes, float]:
    """(payload, milliseconds spent encoding)."""
    t = time.perf_counter()
    data = encode(grid, encoding)
    return data, (time.perf_counter() - t) * 1e3
