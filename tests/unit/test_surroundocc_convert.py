"""SurroundOcc's checkpoints into ours (``m2occ convert surroundocc``), checked against SurroundOcc's own code.

The fixture (``tests/fixtures/surroundocc_small/``) was written by ``scripts/reference/compare_surroundocc.py
--fixture``: SurroundOcc's network at a reduced size built and run by SurroundOcc's code (its reference environment,
not needed here), its weights in its checkpoint format, the real samples' decoded images and calibration, and its
four outputs. The manifest (``tests/fixtures/surroundocc_manifest.json``) lists every key and shape of the published
config as SurroundOcc's code builds it.
"""

from __future__ import annotations

import json
import os
import pickle
from pathlib import Path

import numpy as np
import pytest
import torch
from PIL import Image

from m2occ.model.data.nuscenes import full_extent, input_extent, network_image, normalize_and_pad, normalize_images
from m2occ.model.errors import CheckpointError, ConfigError
from m2occ.model.inference import checkpoint
from m2occ.model.inference.convert import convert_surroundocc, load_pth, target_for
from m2occ.model.inference.predictor import CameraInput, CameraSet, Predictor
from m2occ.model.inference.stages import TorchStages
from m2occ.model.network.config import ModelConfig, get_config
from m2occ.model.network.m2occ import M2Occ

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
SMALL = FIXTURES / "surroundocc_small"
MANIFEST = FIXTURES / "surroundocc_manifest.json"
SAMPLES = ("scene-0061_ca9a282c_mmdet3d-demo", "scene-0916_b5989651_mini-val")
MAX_REL, MIN_AGREEMENT = 1e-3, 0.999
# "At the noise floor", in voxels: the fixture's finest level has 12,800, so one voxel is 0.008 % and the issue's
# 0.001 % cannot be resolved here (the published config's 640,000 can: results/surroundocc). Which near-tie voxels
# flip depends on the CPU's kernels (one more than the floor on an Intel Ice Lake's AVX-512, none on AMD Zen 3).
BEYOND_FLOOR = 2


def assert_at_floor(ours: np.ndarray, floor: np.ndarray, theirs: np.ndarray, what: str) -> None:
    """``ours`` (labels) differ from ``theirs`` on at most ``BEYOND_FLOOR`` voxels more than the floor's labels."""
    n_ours, n_floor = int((ours != theirs).sum()), int((floor != theirs).sum())
    assert n_ours <= n_floor + BEYOND_FLOOR, \
        f"{what}: {n_ours} of {theirs.size} voxels differ from SurroundOcc's, its noise floor {n_floor}"


def _fixture_config() -> ModelConfig:
    return get_config(str(SMALL / "config.json"))


@pytest.fixture(scope="module")
def converted(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("convert") / "converted.safetensors"
    convert_surroundocc(SMALL / "surroundocc.pth", out, _fixture_config(), "mmr_fmm")
    return out


def _our_inputs(inputs: dict, cfg: ModelConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """The fixture's decoded BGR images and calibration as our network's input (SurroundOcc's padding: 0)."""
    rgb = torch.from_numpy(np.ascontiguousarray(inputs["images_bgr"][..., ::-1])).permute(0, 3, 1, 2)
    return normalize_and_pad(rgb, cfg.image_size)[None], torch.from_numpy(inputs["lidar2img"]).float()[None]


def test_fixture_is_small() -> None:
    assert sum(p.stat().st_size for p in SMALL.iterdir()) <= 20e6


@pytest.mark.parametrize("sample", SAMPLES)
def test_converted_fixture_equals_surroundocc_at_every_level(converted: Path, sample: str) -> None:
    loaded = checkpoint.load(converted)
    cfg = loaded.config
    inputs = dict(np.load(SMALL / f"inputs_{sample}.npz"))
    theirs = dict(np.load(SMALL / f"outputs_{sample}.npz"))
    images, l2i = _our_inputs(inputs, cfg)
    with torch.no_grad():
        ours = loaded.model(images, l2i, torch.ones(1, 6, dtype=torch.bool))["aux_logits"]
    noisy = dict(np.load(SMALL / f"floor_labels_{sample}.npz"))  # SurroundOcc against itself, 1e-5 input noise
    assert len(ours) == len(theirs) == len(noisy) == 4
    for i, o in enumerate(ours):
        t = torch.from_numpy(theirs[f"level{i}"])
        assert o[0].shape == t.shape
        rel = float((o[0] - t).abs().max()) / float(t.abs().max())
        agree = float((o[0].argmax(0) == t.argmax(0)).float().mean())
        assert rel <= MAX_REL, f"level {i}: max |delta| is {rel:.2e} of max |logit|"
        assert agree >= MIN_AGREEMENT, f"level {i}: argmax agrees on {100 * agree:.3f} % of voxels"
        assert_at_floor(o[0].argmax(0).numpy(), noisy[f"level{i}"], t.argmax(0).numpy(), f"level {i}")


def test_the_fixture_was_made_by_mmcvs_dcn_and_chains_encoder_layers_with_8_points() -> None:
    """The oracle says which DCN it ran (a shim would make the DCN equal on both sides by construction), and the
    fixture covers the published config's layer chaining and its 8 sampling points at one level."""
    oracle = json.loads((SMALL / "oracle.json").read_text())
    assert not oracle["shim"] and oracle["dcn"].startswith("mmcv-full"), oracle["dcn"]
    cfg = _fixture_config()
    assert max(cfg.encoder_layers) >= 2 and 8 in cfg.num_points


def test_sidecar_lists_every_key_and_the_source(converted: Path) -> None:
    meta = json.loads(converted.with_suffix(".json").read_text())
    source = load_pth(SMALL / "surroundocc.pth")
    keys = meta["keys"]
    # every source key mapped or dropped (rows of a key dropped are listed as KEY[a:b], the key itself mapped)
    assert {s for s, _ in keys["mapped"]} | {s.split("[")[0] for s, _ in keys["dropped"]} == set(source)
    assert all(reason for _, reason in keys["dropped"])
    own = M2Occ(_fixture_config()).state_dict()
    assert {t for _, t in keys["mapped"]} | set(keys["new"]) == set(own)
    # what is new is M²-Occ's own: MMR and FMM's prototypes (zero, so FMM starts as the identity)
    assert {k.split(".")[0] for k in keys["new"]} == {"mmr", "fmm_volumes"}
    assert meta["converted_from"]["sha256"] == checkpoint.sha256_file(SMALL / "surroundocc.pth")
    assert meta["untrained"] == ["mmr"]
    loaded = checkpoint.load(converted)
    assert loaded.model.mmr is None  # served as SurroundOcc serves a missing view until MMR is trained
    for name, value in loaded.model.state_dict().items():
        if name.endswith(".prototypes"):
            assert not value.any()


def test_published_manifest_maps_key_for_key_and_shape_for_shape() -> None:
    manifest = json.loads(MANIFEST.read_text())["keys"]
    assert len(manifest) == 954
    cfg = get_config("paper")
    with torch.device("meta"):
        own = M2Occ(cfg).state_dict()
    filled: set[str] = set()
    for key, shape in manifest.items():
        fate = target_for(key, cfg)
        if isinstance(fate, str):
            continue
        name, transform = fate
        assert name in own, f"{key} -> {name}: no such tensor in the paper network"
        value = torch.empty(shape, device="meta")
        value = transform(value) if transform is not None else value
        assert tuple(value.shape) == tuple(own[name].shape), f"{key}: {shape} -> {name} {tuple(own[name].shape)}"
        filled.add(name)
    new = {k.split(".")[0] for k in own if k not in filled}
    assert new == {"mmr", "fmm_volumes"}, new


class _Hostile:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple:
        return (os.system, (f"touch {self.marker}",))


def test_hostile_pickle_is_refused_and_nothing_is_written(tmp_path: Path) -> None:
    marker = tmp_path / "ran"
    bad = tmp_path / "hostile.pth"
    torch.save({"state_dict": {"img_backbone.conv1.weight": torch.zeros(1)}, "meta": _Hostile(marker)}, bad)
    out = tmp_path / "out.safetensors"
    with pytest.raises(CheckpointError) as err:
        convert_surroundocc(bad, out, get_config("paper"), "mmr_fmm")
    message = str(err.value)
    assert "\n" not in message and "system" in message
    assert not marker.exists() and not out.exists() and not out.with_suffix(".json").exists()
    # a plain (non-torch) pickle asking for code: the same
    raw = tmp_path / "raw.pth"
    raw.write_bytes(pickle.dumps(_Hostile(marker)))
    with pytest.raises(CheckpointError):
        load_pth(raw)
    assert not marker.exists()


def test_shape_mismatch_names_the_key(tmp_path: Path) -> None:
    other = _fixture_config().replace(fpn_channels=32)
    out = tmp_path / "out.safetensors"
    with pytest.raises(CheckpointError, match=r"shape mismatch at source key 'img_neck\."):
        convert_surroundocc(SMALL / "surroundocc.pth", out, other, "mmr_fmm")
    assert not out.exists()


def test_no_semantic_checkpoint_is_refused_by_name(tmp_path: Path) -> None:
    state = load_pth(SMALL / "surroundocc.pth")
    state = {k: (v[:1] if k.startswith("pts_bbox_head.occ.") else v) for k, v in state.items()}
    src = tmp_path / "surroundocc_nosemantic.pth"
    torch.save({"state_dict": state}, src)
    with pytest.raises(CheckpointError, match="no-semantic"):
        convert_surroundocc(src, tmp_path / "out.safetensors", _fixture_config(), "mmr_fmm")


def test_unknown_source_key_is_refused(tmp_path: Path) -> None:
    state = load_pth(SMALL / "surroundocc.pth")
    state["pts_bbox_head.extra_head.weight"] = torch.zeros(3)
    src = tmp_path / "other.pth"
    torch.save({"state_dict": state}, src)
    with pytest.raises(CheckpointError, match="extra_head"):
        convert_surroundocc(src, tmp_path / "out.safetensors", _fixture_config(), "mmr_fmm")


def test_config_file_that_is_not_json_is_a_config_error(tmp_path: Path) -> None:
    bad = tmp_path / "c.json"
    bad.write_text("{")
    with pytest.raises(ConfigError):
        get_config(str(bad))


def _real_sample_dataset(root: Path) -> Path:
    """A SurroundOcc-layout dataset of the two real samples; labels are their LiDAR sweeps voxelised (ground
    below -1.4 m driveable surface, the rest manmade): no nuScenes occupancy labels ship for these samples, and a
    training step needs only labels of the right form."""
    from tests.conftest import SAMPLE_0061, SAMPLE_0916

    root.mkdir(parents=True, exist_ok=True)
    infos = []
    for folder in (SAMPLE_0061, SAMPLE_0916):
        if not folder.is_dir():
            pytest.skip(f"the shared nuScenes sample is not at {folder}")
        cal = json.loads((folder / "calibration.json").read_text())
        cams = {}
        for name, c in cal["cameras"].items():
            s2l = np.linalg.inv(np.array(c["lidar2cam"]["matrix_4x4"]))
            cams[name] = {"data_path": str(folder / c["file"]), "cam_intrinsic": np.array(c["intrinsic_3x3"]),
                          "sensor2lidar_rotation": s2l[:3, :3], "sensor2lidar_translation": s2l[:3, 3],
                          "width": c["width"], "height": c["height"]}
        pts = np.fromfile(folder / cal["lidar"]["file"], dtype=np.float32).reshape(-1, 5)[:, :3]
        idx = np.floor((pts - np.array([-50.0, -50.0, -5.0])) / 0.5).astype(np.int64)
        keep = ((idx >= 0) & (idx < np.array([200, 200, 16]))).all(1)
        idx = np.unique(idx[keep], axis=0)
        label = np.where(idx[:, 2] * 0.5 - 5.0 < -1.4, 11, 15)
        occ = root / f"{cal['sample_token']}.npy"
        np.save(occ, np.concatenate([idx, label[:, None]], 1).astype(np.float32))
        infos.append({"token": cal["sample_token"], "cams": cams, "occ_path": str(occ)})
    with open(root / "infos_train.pkl", "wb") as f:
        pickle.dump({"infos": infos, "metadata": {}}, f)
    return root


def test_fine_tuning_from_the_converted_weights_runs_a_step_on_real_samples(converted: Path, tmp_path: Path) -> None:
    from m2occ.model.jobs.options import TrainOptions
    from m2occ.model.training.train import train

    data = _real_sample_dataset(tmp_path / "data")
    out = tmp_path / "run"
    opts = TrainOptions(config=str(SMALL / "config.json"), variant="mmr_fmm", data=str(data), out=str(out),
                        steps=1, batch_size=1, warmup=0, recipe="both", init=str(converted), progress=False,
                        device="cpu", seed=3)
    train(opts)
    rows = (out / "losses.csv").read_text().splitlines()
    assert len(rows) == 2
    loss = float(rows[1].split(",")[2])
    assert np.isfinite(loss) and loss > 0
    init = json.loads((out / "init.json").read_text())
    assert {k.split(".")[0] for k in init["new"]} == {"mmr"}  # FMM's zero prototypes come with the conversion
    assert not init["dropped"]
    assert init["fmm_prototypes"] == "loaded"


def test_the_dataset_of_a_padding_config_pads_as_surroundocc_for_training_and_evaluation(tmp_path: Path) -> None:
    from m2occ.model.data.nuscenes import OccupancyDataset, load_infos, normalize_sample

    data = _real_sample_dataset(tmp_path / "data")
    cfg = _fixture_config()
    sample = OccupancyDataset(load_infos(data / "infos_train.pkl", data), cfg)[0]
    assert sample["extent"].tolist() == [[180, 320]] * 6  # 1600x900 scaled into 320x192: 12 rows of padding
    x = normalize_sample(sample)
    assert not x[..., 180:, :].any() and x[..., :180, :].abs().sum() > 0
    assert "extent" not in OccupancyDataset(load_infos(data / "infos_train.pkl", data), get_config("tiny"))[0]


def test_the_inverse_mapping_names_every_source_key_of_the_published_config() -> None:
    from m2occ.model.inference.convert import source_for

    cfg = get_config("paper")
    for key in json.loads(MANIFEST.read_text())["keys"]:
        fate = target_for(key, cfg)
        if not isinstance(fate, str):
            assert source_for(fate[0], cfg) == key


def test_a_checkpoint_missing_a_key_is_refused_naming_it_and_accepted_when_allowed(tmp_path: Path) -> None:
    state = load_pth(SMALL / "surroundocc.pth")
    gone = "pts_bbox_head.transfer_conv.0.0.weight"
    del state[gone]
    src = tmp_path / "partial.pth"
    torch.save({"state_dict": state}, src)
    out = tmp_path / "out.safetensors"
    with pytest.raises(CheckpointError) as err:
        convert_surroundocc(src, out, _fixture_config(), "mmr_fmm")
    message = str(err.value)
    assert gone in message and "1 source keys expected" in message and "\n" not in message
    assert "pts_bbox_head.transfer_conv.0.0.bias" in message  # the closest keys that were there
    assert not out.exists() and not out.with_suffix(".json").exists()
    meta = convert_surroundocc(src, out, _fixture_config(), "mmr_fmm", allow_missing=[gone])
    assert meta["left_random"] == ["encoders.0.transfer.weight"] and meta["allow_missing"] == [gone]
    assert json.loads(out.with_suffix(".json").read_text())["left_random"] == ["encoders.0.transfer.weight"]


def test_the_level_embeds_rows_discarded_are_listed_as_dropped(converted: Path) -> None:
    dropped = dict(json.loads(converted.with_suffix(".json").read_text())["keys"]["dropped"])
    rows = [k for k in dropped if "level_embeds[" in k]
    assert rows and all("never reads" in dropped[k] for k in rows)


def _bad_files(tmp_path: Path) -> dict[str, Path]:
    import zipfile

    files = {"text": tmp_path / "text.pth", "folder": tmp_path / "folder.pth", "unreadable": tmp_path / "no-read.pth",
             "protocol": tmp_path / "protocol.pth", "zip": tmp_path / "zip.pth", "non-tensors": tmp_path / "nt.pth",
             "empty": tmp_path / "empty.pth", "random": tmp_path / "random.pth"}
    files["text"].write_text("hello")
    files["folder"].mkdir()
    files["unreadable"].write_bytes(b"x")
    files["unreadable"].chmod(0)
    files["protocol"].write_bytes(b"\x80\x09" + b"\x00" * 32)  # a pickle protocol that does not exist
    with zipfile.ZipFile(files["zip"], "w") as z:
        z.writestr("hello.txt", "not torch's")
    torch.save({"state_dict": {"img_backbone.conv1.weight": torch.zeros(1), "meta": "text", "n": 3}},
               files["non-tensors"])
    files["empty"].write_bytes(b"")
    files["random"].write_bytes(os.urandom(4096))
    return files


def test_every_unreadable_file_is_one_line_exit_2_and_nothing_written(tmp_path: Path) -> None:
    from m2occ.cli import main

    for kind, path in _bad_files(tmp_path).items():
        if kind == "unreadable" and os.geteuid() == 0:
            continue  # root reads a file whatever its mode (checked by its own test below, as a user would)
        out = tmp_path / f"{kind}.safetensors"
        with pytest.raises(CheckpointError) as err:
            load_pth(path)
        assert "\n" not in str(err.value) and str(path) in str(err.value), (kind, err.value)
        assert main(["convert", "surroundocc", str(path), "--out", str(out)]) == 2, kind
        assert not out.exists() and not out.with_suffix(".json").exists(), kind


def test_an_unreadable_file_is_named_with_the_reason(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "no-read.pth"
    path.write_bytes(b"x")
    real_open = Path.open

    def refuse(self, *a, **k):  # what a user without the permission gets, also when the tests run as root
        if self == path:
            raise PermissionError(13, "Permission denied")
        return real_open(self, *a, **k)

    monkeypatch.setattr(Path, "open", refuse)
    with pytest.raises(CheckpointError, match="cannot be read .Permission denied."):
        load_pth(path)


# ---- the serving path: a request's images as the service hands them to the Predictor ---------------------------
SERVED_RUNTIMES = ("eager", "openvino", "onnxruntime")


def _request(inputs: dict, cfg: ModelConfig) -> CameraSet:
    """The fixture's decoded images as the service's decoder hands them on (RGB at their own size, 320x180 in a
    320x192 input: 12 rows of padding), with their calibration."""
    cams = []
    for name, bgr, l2i in zip(cfg.camera_names, inputs["images_bgr"], inputs["lidar2img"], strict=True):
        h, w = bgr.shape[:2]
        cams.append(CameraInput(name, Image.fromarray(np.ascontiguousarray(bgr[..., ::-1])), w, h, lidar2img=l2i))
    return CameraSet(cams)


@pytest.fixture(scope="module")
def served(converted: Path, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Predictor]:
    cache = tmp_path_factory.mktemp("cache")
    return {rt: Predictor.load(converted, runtime=rt, precision="fp32", threads=2, cache_dir=cache)
            for rt in SERVED_RUNTIMES}


def test_network_images_with_their_extent_normalise_to_surroundoccs_zero_padding() -> None:
    cfg = _fixture_config()
    raw = torch.randint(0, 256, (2, 3, 180, 320), dtype=torch.uint8, generator=torch.Generator().manual_seed(0))
    padded = torch.stack([network_image(Image.fromarray(r.permute(1, 2, 0).numpy()), (320, 180), cfg) for r in raw])
    extent = input_extent(cfg, [(320, 180), (320, 180)])
    assert extent.tolist() == [[180, 320], [180, 320]] and padded.shape[-2:] == cfg.image_size
    assert torch.equal(normalize_images(padded, extent), normalize_and_pad(raw, cfg.image_size))
    # without it the uint8 fill is what the network sees: near 0, not 0 (what the service served before)
    assert not torch.equal(normalize_images(padded), normalize_and_pad(raw, cfg.image_size))
    assert input_extent(get_config("small"), [(1600, 900)]) is None  # a config that resizes does not pad


@pytest.mark.parametrize("runtime", SERVED_RUNTIMES)
def test_every_runtimes_backbone_pads_as_surroundocc(served: dict[str, Predictor], runtime: str) -> None:
    """The backbone stage each runtime serves, fed the service's padded uint8 images and their extent, gives the
    features of SurroundOcc's input (normalised, then 0) to float rounding; the uint8 fill alone does not."""
    p = served[runtime]
    inputs = dict(np.load(SMALL / f"inputs_{SAMPLES[1]}.npz"))
    images, _, _, _, extent = p.prepare(_request(inputs, p.cfg))
    exact, _ = _our_inputs(inputs, p.cfg)
    with torch.no_grad():
        ref = p.model.backbone(exact[0])
    stages = p.runtime.stages if runtime != "eager" else TorchStages(p.model)
    got = stages.backbone(images[0], extent)
    unmasked = stages.backbone(images[0], full_extent(p.cfg, 6))
    for r, g, u in zip(ref, got, unmasked, strict=True):
        scale = float(r.abs().max())
        assert float((g - r).abs().max()) <= 1e-5 * scale
        assert float((u - r).abs().max()) > 3e-5 * scale  # sharp enough to see the old padding (6e-5 to 2e-3)


@pytest.mark.parametrize("sample", SAMPLES)
@pytest.mark.parametrize("runtime", SERVED_RUNTIMES)
def test_the_served_labels_sit_at_surroundoccs_noise_floor(served: dict[str, Predictor], runtime: str,
                                                           sample: str) -> None:
    """Through ``Predictor.predict``, as the service calls it (the request's images, its calibration), with and
    without a camera: the labels against SurroundOcc's finest level, at least as close as its own 1e-5 noise."""
    p = served[runtime]
    inputs = dict(np.load(SMALL / f"inputs_{sample}.npz"))
    theirs = np.load(SMALL / f"outputs_{sample}.npz")["level3"].argmax(0)
    floor = np.load(SMALL / f"floor_labels_{sample}.npz")["level3"]
    got = p.predict(_request(inputs, p.cfg)).labels
    assert getattr(p.runtime, "fallbacks", 0) == 0  # served by the runtime named, not by eager behind it
    assert_at_floor(got, floor, theirs, runtime)
    if runtime != "eager":  # a camera out: the staged runtime answers as eager does (its backbone skips the view)
        req = _request(inputs, p.cfg)
        req.cameras[3].image = None
        a, b = served["eager"].predict(req).labels, p.predict(req).labels
        assert float((a == b).mean()) >= 0.9999


def test_the_whole_graph_pads_as_surroundocc_with_the_rigs_extent_by_default(served: dict[str, Predictor],
                                                                          tmp_path: Path) -> None:
    """The whole graph (what Triton serves, ``m2occ export``) of a padding config takes ``extent``, an initializer
    holding the nuScenes rig's (what a caller that sends only the three OIP inputs gets)."""
    import onnxruntime as ort

    from m2occ.model.inference.export import export_onnx, whole_graph_feed

    p = served["eager"]
    inputs = dict(np.load(SMALL / f"inputs_{SAMPLES[0]}.npz"))
    images, l2i, mask, _, extent = p.prepare(_request(inputs, p.cfg))
    session = ort.InferenceSession(str(export_onnx(p.model, tmp_path / "m.onnx")), providers=["CPUExecutionProvider"])
    assert [i.name for i in session.get_inputs()] == ["images", "lidar2img", "view_mask"]
    feed = whole_graph_feed(p.model, images, l2i, mask, extent)
    ref = p.predict(_request(inputs, p.cfg)).labels
    given = session.run(["labels"], feed)[0][0]
    default = session.run(["labels"], {k: v for k, v in feed.items() if k != "extent"})[0][0]
    assert float((given == ref).mean()) >= 0.9999 and float((default == ref).mean()) >= 0.9999
    unpadded = session.run(["labels"], {**feed, "extent": full_extent(p.cfg, 6).numpy()})[0][0]
    assert not np.array_equal(unpadded, given)  # the extent input is used: a whole-input extent answers otherwise



def test_convert_writes_a_record_against_eager_on_a_real_frame_and_auto_then_serves_a_graph_runtime(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``m2occ convert`` then ``m2occ serve --checkpoint``: the record it writes qualifies the graph runtimes (their
    grids are eager's), so auto times them and serves the fastest, not fp32 eager."""
    from m2occ.cli import main
    from m2occ.model.evaluation.accuracy import DEMO_FRAME
    from m2occ.model.inference.autoselect import EAGER_BOUND, within_bound

    out = tmp_path / "c.safetensors"
    assert main(["convert", "surroundocc", str(SMALL / "surroundocc.pth"), "--out", str(out), "--config",
                 str(SMALL / "config.json"), "--frames", str(DEMO_FRAME), "--no-progress"]) == 0
    printed = capsys.readouterr().out  # auto's timing, each full frame against eager's, and what it serves
    assert "| eager/fp32 |" in printed and "1.00x |" in printed and "(chosen)" in printed
    record = json.loads(checkpoint.accuracy_path(out).read_text())
    assert record["against"] == "eager/fp32" and record["frames"] == 1 and record["sha256"] == checkpoint.load(out).sha256
    assert record["settings"] == ["full", "missing:CAM_BACK", "missing:CAM_BACK+CAM_FRONT_LEFT+CAM_BACK_RIGHT"]
    assert {"openvino/fp32", "onnxruntime/fp32"} <= set(record["rows"])
    for name, row in record["rows"].items():
        assert row["min_iou"] >= 100 - EAGER_BOUND and row["min_miou"] >= 100 - EAGER_BOUND, name
        assert within_bound(record, *name.split("/"), int8_sha=row.get("int8_sha256"))
    p = Predictor.load(out, runtime="auto", precision="auto", threads=2, cache_dir=tmp_path / "cache")
    choice = p.info()["runtime_choice"]
    assert choice["how"] == "measured" and len(choice["table"]) >= 3 and p.runtime.name != "eager"


def test_convert_without_accuracy_writes_no_record_and_auto_serves_eager(tmp_path: Path) -> None:
    from m2occ.cli import main

    out = tmp_path / "c.safetensors"
    assert main(["convert", "surroundocc", str(SMALL / "surroundocc.pth"), "--out", str(out), "--config",
                 str(SMALL / "config.json"), "--no-accuracy"]) == 0
    assert not checkpoint.accuracy_path(out).exists()
    p = Predictor.load(out, runtime="auto", precision="auto", threads=2, cache_dir=tmp_path / "cache")
    assert (p.runtime.name, p.runtime.precision) == ("eager", "fp32")


def test_accuracy_frames_refuses_a_folder_without_calibration(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from m2occ.cli import main

    assert main(["accuracy", "--frames", str(tmp_path)]) == 2
    assert "--frames" in capsys.readouterr().err
