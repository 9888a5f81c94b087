import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from m2occ.model.data import synth
from m2occ.model.network.rig import Rig
from m2occ.proto.codec import ENCODINGS, CodecError, decode, encode

REPO = Path(__file__).resolve().parents[2]

grids = st.tuples(st.integers(1, 12), st.integers(1, 12), st.integers(1, 6)).flatmap(
    lambda shape: arrays(np.uint8, shape, elements=st.sampled_from([0, 0, 0, 0, 1, 4, 11, 16, 255]))
)


@pytest.mark.parametrize("encoding", ENCODINGS)
@settings(max_examples=60, deadline=None)
@given(grid=grids)
def test_random_grids_round_trip_bit_exactly(encoding, grid):
    out = decode(encode(grid, encoding), grid.shape, encoding)
    assert out.dtype == np.uint8 and np.array_equal(out, grid)


@pytest.fixture(scope="module")
def scene_grid() -> np.ndarray:
    """A synthetic scene's label grid as a prediction would look (no 255)."""
    scene = synth.make_scene(3)
    _, labels, _ = synth.scene_labels(scene, synth.scene_rig(scene, Rig.nuscenes()), 160, 90)
    return np.where(labels == 255, 0, labels).astype(np.uint8)


@pytest.mark.parametrize("encoding", ENCODINGS)
def test_real_grid_round_trips_and_zstd_is_small(encoding, scene_grid):
    grid = scene_grid
    data = encode(grid, encoding)
    assert np.array_equal(decode(data, grid.shape, encoding), grid)
    if encoding == "zstd":
        assert len(data) < grid.size / 50


@pytest.mark.parametrize("encoding", ["zstd", "lz4", "rle", "sparse", "raw"])
def test_forged_payloads_are_refused(encoding):
    grid = np.zeros((4, 4, 2), np.uint8)
    grid[1, 2, 1] = 7
    data = encode(grid, encoding)
    with pytest.raises(CodecError):
        decode(data + b"\x01\x02\x03", (4, 4, 2), encoding)
    with pytest.raises(CodecError):
        decode(data, (9, 9, 9) if encoding != "sparse" else (1, 1, 1), encoding)


def test_unknown_encoding_and_bad_shapes():
    with pytest.raises(CodecError, match="unknown encoding"):
        encode(np.zeros((2, 2, 2), np.uint8), "gzip")
    with pytest.raises(CodecError):
        encode(np.zeros((2, 2), np.uint8), "raw")
    with pytest.raises(CodecError):
        decode(b"", (0, 1, 1), "raw")


@pytest.mark.parametrize("proto", ["m2occ/proto/v1/occupancy.proto", "m2occ/proto/oip/grpc_predict_v2.proto"])
def test_generated_proto_code_is_fresh(tmp_path, proto):
    """The committed *_pb2*.py equal what proto/generate.sh makes from the .proto files."""
    src = REPO / "proto"
    subprocess.run([sys.executable, "-m", "grpc_tools.protoc", "-I", str(src), f"--python_out={tmp_path}",
                    f"--pyi_out={tmp_path}", f"--grpc_python_out={tmp_path}", proto], check=True)
    folder, stem = Path(proto).parent, Path(proto).stem
    for name in (f"{stem}_pb2.py", f"{stem}_pb2.pyi", f"{stem}_pb2_grpc.py"):
        fresh = (tmp_path / folder / name).read_text()
        committed = (src / folder / name).read_text()
        assert fresh == committed, f"{name} is stale: run proto/generate.sh"
