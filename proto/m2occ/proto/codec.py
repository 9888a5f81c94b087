"""Voxel-grid encodings, shared by the server and the client SDK (one implementation, both ends).

A grid is uint8 [X, Y, Z] in C order ("xyz": x slowest). Encodings, all bit-exact round trips:

* ``raw``    the C-order bytes.
* ``zstd``   zstandard (level 3) of the raw bytes. The default.
* ``lz4``    an LZ4 frame of the raw bytes.
* ``rle``    runs over the C-order sequence: records of (uint8 value, uint32 little-endian run length).
* ``sparse`` the non-empty voxels in C order: records of (int16 x, int16 y, int16 z, uint8 label),
             little endian, 7 bytes each; every voxel not listed is 0 (empty).

Decoding checks sizes and indices, so a truncated or forged payload raises ``CodecError`` instead
of returning a wrong grid.

A grid in JSON has one form, written by ``grid_to_json`` and read by ``grid_from_json``: ``{"shape", "dtype":
"uint8", "order": "xyz", "encoding", "data": base64 of the payload}`` plus what its writer adds (the service's
reply its ``pc_range``, ``voxel_size`` and ``frame``; a scoring output the grid's ``sha256``).
"""

from __future__ import annotations

import base64

import lz4.frame
import numpy as np
import zstandard

ENCODINGS = ("zstd", "lz4", "rle", "sparse", "raw")
_RLE = np.dtype([("v", "u1"), ("n", "<u4")])
_SPARSE = np.dtype([("x", "<i2"), ("y", "<i2"), ("z", "<i2"), ("v", "u1")])
_MAX_VOXELS = 1 << 28  # refuse to allocate absurd grids from a forged header


class CodecError(ValueError):
    """A payload that does not decode to the announced grid, or an unknown encoding."""


def _check_encoding(encoding: str) -> None:
    if encoding not in ENCODINGS:
        raise CodecError(f"unknown encoding {encoding!r}; choose one of {list(ENCODINGS)}")


def encode(grid: np.ndarray, encoding: str = "zstd") -> bytes:
    """uint8 [X, Y, Z] -> payload bytes."""
    _check_encoding(encoding)
    if grid.dtype != np.uint8 or grid.ndim != 3:
        raise CodecError(f"grid must be uint8 [X, Y, Z], got {grid.dtype} {grid.shape}")
    if max(grid.shape) > 32767:
        raise CodecError("grid axes must be < 32768")
    flat = np.ascontiguousarray(grid).reshape(-1)
    if encoding == "raw":
        return flat.tobytes()
    if encoding == "zstd":
        return zstandard.ZstdCompressor(level=3).compress(flat.tobytes())
    if encoding == "lz4":
        return lz4.frame.compress(flat.tobytes())
    if encoding == "rle":
        if flat.size == 0:
            return b""
        starts = np.concatenate([[0], np.flatnonzero(flat[1:] != flat[:-1]) + 1])
        lengths = np.diff(np.concatenate([starts, [flat.size]]))
        rec = np.empty(len(starts), dtype=_RLE)
        rec["v"] = flat[starts]
        rec["n"] = lengths
        return rec.tobytes()
    idx = np.argwhere(grid > 0)
    rec = np.empty(len(idx), dtype=_SPARSE)
    rec["x"], rec["y"], rec["z"] = idx[:, 0], idx[:, 1], idx[:, 2]
    rec["v"] = grid[grid > 0]
    return rec.tobytes()


def decode(data: bytes, shape: tuple[int, int, int] | list[int], encoding: str = "zstd") -> np.ndarray:
    """payload bytes -> uint8 [X, Y, Z]."""
    _check_encoding(encoding)
    shape = tuple(int(s) for s in shape)
    if len(shape) != 3 or any(s <= 0 for s in shape):
        raise CodecError(f"shape must be 3 positive ints, got {shape}")
    n = shape[0] * shape[1] * shape[2]
    if n > _MAX_VOXELS:
        raise CodecError(f"grid of {n} voxels is too large")
    if encoding == "raw":
        raw = bytes(data)
    elif encoding == "zstd":
        try:
            if zstandard.frame_content_size(data) != n:
                raise CodecError(f"zstd frame holds {zstandard.frame_content_size(data)} bytes, grid {shape} needs {n}")
            d = zstandard.ZstdDecompressor().decompressobj()
            raw = d.decompress(data)
            if d.unused_data or not d.eof:
                raise CodecError("zstd payload has trailing or missing data")
        except zstandard.ZstdError as exc:
            raise CodecError(f"zstd: {exc}") from exc
    elif encoding == "lz4":
        try:
            d = lz4.frame.LZ4FrameDecompressor()
            raw = d.decompress(data, max_length=n + 1)
            if d.unused_data or not d.eof:
                raise CodecError("lz4 payload has trailing or missing data")
        except RuntimeError as exc:
            raise CodecError(f"lz4: {exc}") from exc
    elif encoding == "rle":
        if len(data) % _RLE.itemsize:
            raise CodecError("rle payload is not a whole number of records")
        rec = np.frombuffer(data, dtype=_RLE)
        if int(rec["n"].astype(np.int64).sum()) != n:
            raise CodecError(f"rle runs cover {int(rec['n'].sum())} voxels, grid has {n}")
        return np.repeat(rec["v"], rec["n"].astype(np.int64)).reshape(shape)
    else:
        if len(data) % _SPARSE.itemsize:
            raise CodecError("sparse payload is not a whole number of records")
        rec = np.frombuffer(data, dtype=_SPARSE)
        idx = np.stack([rec["x"], rec["y"], rec["z"]], 1).astype(np.int64)
        if len(idx) and ((idx < 0).any() or (idx >= np.array(shape)).any()):
            raise CodecError("sparse voxel index outside the grid")
        out = np.zeros(shape, dtype=np.uint8)
        out[idx[:, 0], idx[:, 1], idx[:, 2]] = rec["v"]
        return out
    if len(raw) != n:
        raise CodecError(f"payload decodes to {len(raw)} bytes, grid {shape} needs {n}")
    return np.frombuffer(raw, dtype=np.uint8).reshape(shape).copy()


def grid_to_json(payload: bytes, shape: tuple[int, int, int] | list[int], encoding: str, **extra: object) -> dict:
    """An encoded grid's JSON form (module docstring); ``extra`` fields follow the grid's own."""
    _check_encoding(encoding)
    return {"shape": [int(x) for x in shape], "dtype": "uint8", "order": "xyz", "encoding": encoding,
            "data": base64.b64encode(payload).decode(), **extra}


def grid_from_json(d: dict) -> np.ndarray:
    """uint8 [X, Y, Z] from ``grid_to_json``'s form; ``CodecError`` for a malformed one."""
    try:
        payload = base64.b64decode(d["data"], validate=True)
        shape, encoding = d["shape"], d["encoding"]
    except (KeyError, TypeError, ValueError) as exc:
        raise CodecError(f"not a grid in JSON ({exc})") from exc
    return decode(payload, shape, encoding)
