"""The static graph, its ONNX export and the runtimes: every one gives eager's answer, for any rig and view mask."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from m2occ.model.data.nuscenes import normalize_images
from m2occ.model.data.synth import scene_rig
from m2occ.model.errors import ConfigError
from m2occ.model.inference import runtime as runtime_module
from m2occ.model.inference.autoselect import make_runtime
from m2occ.model.inference.capabilities import (
    cpu_model,
    openvino_bf16_native,
    openvino_core,
    resolve_precision,
    resolve_runtime,
    runnable_here,
)
from m2occ.model.inference.export import GraphModel, export_onnx, graph_slots, nominal_table
from m2occ.model.inference.runtime import GraphRuntime, wait_for_background_compiles
from m2occ.model.inference.stages import (
    OpenVINOStages,
    OrtStages,
    TorchStages,
    export_stages,
    filled_names,
    level_names,
    run_stages,
    stages_of,
)
from m2occ.model.inference.triton import triton_config, triton_spec, write_triton_repository
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.lifting import views_per_voxel
from m2occ.model.network.m2occ import M2Occ, neighbour_table
from m2occ.model.network.rig import Rig

REPO = Path(__file__).resolve().parents[2]
MASKS = ([], [0], [3], [1, 2, 4], [0, 1, 2, 3, 4], [0, 1, 2, 3, 4, 5])


def _model(variant: str, seed: int = 0) -> M2Occ:
    torch.manual_seed(seed)
    model = M2Occ(variant_config(get_config("tiny"), variant)).eval()
    if model.fmm is not None or model.fmm_volumes is not None:  # FMM starts as the identity: give it memories
        for buf in model.buffers():
            if buf.dim() == 3:
                buf.normal_(0, 0.5)
    return model


def _tilted(model: M2Occ, pitch: float, roll: float) -> torch.Tensor:
    """lidar2img [1, N, 4, 4] of the nuScenes rig tilted by ``pitch``, ``roll`` radians (as a synthetic scene's;
    the tests tilt it by tens of degrees, so that strips and camera overlaps really change)."""
    class _Scene:
        rig_tilt = (pitch, roll)

    rig = scene_rig(_Scene(), Rig.nuscenes())
    return rig.subset(list(model.cfg.camera_names)).lidar2img(model.cfg.image_size).unsqueeze(0)


def _frame(model: M2Occ, seed: int = 1) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    return torch.randint(0, 256, (1, len(model.cfg.camera_names), 3, *model.cfg.image_size), generator=g,
                         dtype=torch.uint8)


def _mask(n: int, missing: list[int]) -> torch.Tensor:
    m = torch.ones(1, n, dtype=torch.bool)
    m[0, missing] = False
    return m


@pytest.mark.parametrize("variant", ["baseline", "mmr", "mmr_fmm", "mmr_fmm_multi"])
def test_the_static_graph_equals_eager_for_every_mask_and_a_tilted_rig(variant):
    model = _model(variant)
    images = normalize_images(_frame(model))
    for l2i in (_tilted(model, 0.0, 0.0), _tilted(model, 0.9, -0.7)):
        table = neighbour_table(l2i[0], model.cfg.image_size, model.cfg.fpn_strides[-1]).tensor()
        slots = views_per_voxel(model.cfg.pc_range, model.cfg.volume_sizes, l2i, model.cfg.image_size)
        for missing in MASKS:
            mask = _mask(6, missing)
            with torch.inference_mode():
                ref = model(images, l2i, mask)["logits"]
                got = model.forward_graph(images, l2i, mask, table, slots)
            assert torch.allclose(ref, got, atol=1e-4, rtol=1e-4), (variant, missing, (ref - got).abs().max())


def test_the_graph_reads_the_table_it_is_given():
    model = _model("mmr")
    images = normalize_images(_frame(model))
    l2i = _tilted(model, 0.0, 0.0)
    table = nominal_table(model)
    wider = table.clone()
    wider[:, 2:] = torch.clamp(wider[:, 2:] + 2, max=model.mmr.w // 2)
    mask = _mask(6, [3])
    with torch.inference_mode():
        a = model.forward_graph(images, l2i, mask, table, 2)
        b = model.forward_graph(images, l2i, mask, wider, 2)
    assert not torch.allclose(a, b)


class CountingStages(TorchStages):
    """The torch stages, recording the batch each stage is called with."""

    def __init__(self, model: M2Occ) -> None:
        super().__init__(model, slots=4)  # 4 slots: enough for the tilted rig
        self.calls: list[tuple[str, int]] = []

    def backbone(self, images, extent):
        self.calls.append(("backbone", images.shape[0]))
        return super().backbone(images, extent)

    def mmr(self, feats, present, table, targets):
        self.calls.append(("mmr", targets.shape[0]))
        return super().mmr(feats, present, table, targets)


@pytest.mark.parametrize("variant", ["baseline", "mmr_fmm"])
def test_the_staged_graphs_equal_eager_and_each_stage_sees_only_its_views(variant):
    model = _model(variant)
    images = _frame(model)
    stages = CountingStages(model)
    for l2i in (_tilted(model, 0.0, 0.0), _tilted(model, 0.9, -0.7)):
        for missing in MASKS[:-1]:  # a frame without any camera runs in eager (GraphRuntime)
            mask = _mask(6, missing)
            stages.calls.clear()
            labels, _, rec = run_stages(model, images, l2i, mask, stages)
            with torch.inference_mode():
                ref = model(normalize_images(images), l2i, mask)
            # the missing views' backbone is never run; MMR runs on the missing views alone, and not at all when none is
            want = [("backbone", 6 - len(missing))] + ([("mmr", len(missing))] if missing and model.mmr else [])
            assert stages.calls == want
            assert rec.tolist() == ref["reconstructed"][0].tolist()
            agree = float((labels == ref["logits"][0].argmax(0)).float().mean())
            assert agree >= 0.999, (variant, missing, agree)


def test_mmr_in_graph_form_reconstructs_exactly_what_mmr_does():
    model = _model("mmr_fmm")
    cfg = model.cfg
    l2i = _tilted(model, 0.9, -0.7)
    table = neighbour_table(l2i[0], cfg.image_size, cfg.fpn_strides[-1])
    torch.manual_seed(1)
    feats = [torch.randn(1, 6, cfg.fpn_channels, cfg.image_height // s, cfg.image_width // s) for s in cfg.fpn_strides]
    for skip in (False, True):
        model.mmr.strip_skip = skip
        for missing in ([3], [1, 2], [0, 1, 2, 3, 4]):
            present = _mask(6, missing)
            masked = [f * present.view(1, 6, 1, 1, 1) for f in feats]
            with torch.inference_mode():
                want = model.mmr(masked, present, [table])[0]
                got = model.mmr.reconstruct_views(masked, present, table.tensor(), torch.tensor(missing))
            for g, w in zip(got, want, strict=True):
                assert torch.allclose(g, w, atol=1e-5), (skip, missing)
    model.mmr.strip_skip = False


@pytest.fixture(scope="module")
def stages(tmp_path_factory) -> tuple[M2Occ, dict[str, Path]]:
    model = _model("mmr_fmm")
    return model, export_stages(model, tmp_path_factory.mktemp("stages"))


def test_a_model_without_mmr_has_no_mmr_stage(tmp_path):
    model = _model("baseline")
    assert stages_of(model) == ("backbone", "decoder")
    assert sorted(export_stages(model, tmp_path)) == ["backbone", "decoder"]


def test_the_exported_stages_take_any_number_of_views_and_the_decoder_fixed_shapes(stages):
    import onnxruntime as ort

    model, paths = stages
    assert list(paths) == ["backbone", "mmr", "decoder"] and all(p.is_file() for p in paths.values())
    bb = ort.InferenceSession(str(paths["backbone"]), providers=["CPUExecutionProvider"])
    mmr = ort.InferenceSession(str(paths["mmr"]), providers=["CPUExecutionProvider"])
    dec = ort.InferenceSession(str(paths["decoder"]), providers=["CPUExecutionProvider"])
    assert [i.name for i in bb.get_inputs()] == ["images"] and [o.name for o in bb.get_outputs()] == level_names(model)
    assert [i.name for i in mmr.get_inputs()] == [*level_names(model), "present", "table", "targets"]
    assert [o.name for o in mmr.get_outputs()] == filled_names(model)
    assert [i.name for i in dec.get_inputs()] == [*level_names(model), "lidar2img", "usable"]
    assert all(isinstance(d, int) for i in dec.get_inputs() for d in i.shape)  # static: no symbolic dimension
    images = _frame(model)[0]
    with torch.inference_mode():
        ref = model.backbone(normalize_images(images))
    for v in (1, 4, 6):
        outs = bb.run(None, {"images": images[:v].numpy()})
        for got, want in zip(outs, ref, strict=True):
            assert got.shape[0] == v and np.allclose(got, want[:v].numpy(), atol=1e-3)


@pytest.mark.parametrize("backend", ["openvino", "openvino-static", "onnxruntime"])
def test_the_exported_stages_run_as_the_torch_stages(stages, backend):
    """ONNX Runtime and OpenVINO with their dynamic graphs, and OpenVINO with a static graph per view count and
    missing-view count (``specialise``)."""
    model, paths = stages
    if backend == "onnxruntime":
        graph = OrtStages(model, paths, 1)
    else:
        graph = OpenVINOStages(model, paths, {"INFERENCE_PRECISION_HINT": "f32"})
        if backend == "openvino-static":
            graph.specialise()
            assert graph.specialised.is_set()
            assert {f"backbone/{v}" for v in range(1, 7)} | {f"mmr/{m}" for m in range(1, 6)} <= set(graph.requests())
    torch_stages = TorchStages(model)
    images, l2i = _frame(model), _tilted(model, 0.0, 0.0)
    for missing in ([], [3], [1, 2], [0, 1, 2, 3, 4]):
        mask = _mask(6, missing)
        table = neighbour_table(l2i[0], model.cfg.image_size, model.cfg.fpn_strides[-1]).tensor()
        if missing:  # MMR's graph alone, at this number of targets
            feats = [f * mask.view(1, 6, 1, 1, 1) for f in _example_feats(model)]
            targets = torch.tensor(missing)
            for g, w in zip(graph.mmr(feats, mask, table, targets), torch_stages.mmr(feats, mask, table, targets),
                            strict=True):
                assert g.shape == w.shape and torch.allclose(g, w, atol=1e-4), (backend, missing)
        got, conf, rec = run_stages(model, images, l2i, mask, graph)
        want, want_conf, want_rec = run_stages(model, images, l2i, mask, torch_stages)
        assert torch.equal(rec, want_rec) and float((got == want).float().mean()) >= 0.999
        assert int((conf.int() - want_conf.int()).abs().max()) <= 1


def _example_feats(model: M2Occ) -> list[torch.Tensor]:
    cfg = model.cfg
    torch.manual_seed(2)
    return [torch.randn(1, 6, cfg.fpn_channels, cfg.image_height // s, cfg.image_width // s) for s in cfg.fpn_strides]


@pytest.fixture(scope="module")
def exported(tmp_path_factory) -> tuple[M2Occ, Path, Path]:
    model = _model("mmr_fmm")
    d = tmp_path_factory.mktemp("onnx")
    return model, export_onnx(model, d / "with-default.onnx"), export_onnx(model, d / "plain.onnx", table_default=False)


def test_onnx_runtime_and_openvino_give_eagers_labels_with_each_frames_own_table(exported):
    import onnxruntime as ort

    model, with_default, plain = exported
    images = _frame(model)
    l2i = _tilted(model, 0.8, 0.6)
    table = neighbour_table(l2i[0], model.cfg.image_size, model.cfg.fpn_strides[-1]).tensor()
    assert not torch.equal(table, nominal_table(model))  # the tilt moves a strip: the frame's table is needed
    session = ort.InferenceSession(str(with_default), providers=["CPUExecutionProvider"])
    assert [i.name for i in session.get_inputs()] == ["images", "lidar2img", "view_mask"]  # what Triton sees
    # fp32 said explicitly: without a hint OpenVINO runs bf16 on a CPU with AMX
    compiled = openvino_core().compile_model(str(plain), "CPU", {"INFERENCE_PRECISION_HINT": "f32"})
    graph = GraphModel(model, graph_slots(model))
    for missing in MASKS:
        mask = _mask(6, missing)
        with torch.inference_mode():
            ref_labels, ref_conf = graph(images, l2i, mask, table)
            eager = model(normalize_images(images), l2i, mask)["logits"][0].argmax(0).to(torch.uint8)
        assert float((ref_labels[0] == eager).float().mean()) >= 0.999
        feed = {"images": images.numpy(), "lidar2img": l2i.numpy(), "view_mask": mask.numpy(),
                "mmr_table": table.numpy()}
        labels, conf = session.run(["labels", "confidence"], feed)
        assert float((labels == ref_labels.numpy()).mean()) >= 0.999
        assert np.abs(conf.astype(int) - ref_conf.numpy().astype(int)).max() <= 1
        res = compiled.create_infer_request().infer(feed)
        assert float((np.asarray(res[compiled.outputs[0]]) == ref_labels.numpy()).mean()) >= 0.999


def test_the_exported_batch_dimension_is_dynamic(exported):
    import onnxruntime as ort

    model, with_default, _ = exported
    session = ort.InferenceSession(str(with_default), providers=["CPUExecutionProvider"])
    images = torch.cat([_frame(model, 1), _frame(model, 2)])
    l2i = _tilted(model, 0.0, 0.0).expand(2, -1, -1, -1).contiguous()
    mask = torch.cat([_mask(6, []), _mask(6, [2, 5])])
    labels, _ = session.run(None, {"images": images.numpy(), "lidar2img": l2i.numpy(), "view_mask": mask.numpy()})
    for i in range(2):
        one, _ = session.run(None, {"images": images[i:i + 1].numpy(), "lidar2img": l2i[i:i + 1].numpy(),
                                    "view_mask": mask[i:i + 1].numpy()})
        assert float((labels[i] == one[0]).mean()) >= 0.999


def test_the_triton_repository_is_a_valid_model_config_with_our_oip_tensors(exported, tmp_path):
    from m2occ.service.wire import oip_inputs, oip_outputs

    model, with_default, _ = exported
    spec = triton_spec(model, max_batch_size=4)
    repo = write_triton_repository(with_default, tmp_path / "repo", spec)
    assert (repo / "1" / "model.onnx").read_bytes() == with_default.read_bytes()
    text = (repo / "config.pbtxt").read_text()
    assert text == triton_config(spec)
    cfg = model.cfg
    meta = {"camera_names": list(cfg.camera_names), "image_size": list(cfg.image_size),
            "grid_shape": list(cfg.grid_size)}
    py = REPO / ".venv-oip" / "bin" / "python"
    if not py.is_file():
        pytest.skip("the stock tritonclient environment (.venv-oip, scripts/setup.sh) is missing")
    # Triton's own ModelConfig message (tritonclient ships it) parses the file: every field name and enum is real
    code = ("import sys, json; from google.protobuf import text_format; "
            "from tritonclient.grpc import model_config_pb2 as m; "
            "c = text_format.Parse(open(sys.argv[1]).read(), m.ModelConfig()); "
            "t = lambda x: m.DataType.Name(x.data_type)[5:].replace('BOOL', 'BOOL'); "
            "print(json.dumps({'name': c.name, 'backend': c.backend, 'max_batch_size': c.max_batch_size, "
            "'inputs': [[i.name, t(i), list(i.dims)] for i in c.input], "
            "'outputs': [[o.name, t(o), list(o.dims)] for o in c.output], "
            "'batching': list(c.dynamic_batching.preferred_batch_size)}))")
    out = subprocess.run([str(py), "-c", code, str(repo / "config.pbtxt")], capture_output=True, text=True,
                         check=True)
    import json

    parsed = json.loads(out.stdout)
    assert parsed["name"] == "m2occ" and parsed["backend"] == "onnxruntime" and parsed["max_batch_size"] == 4
    assert parsed["inputs"] == [[s["name"], s["datatype"], s["shape"]] for s in oip_inputs(meta)]
    assert parsed["outputs"] == [[s["name"], s["datatype"], s["shape"]] for s in oip_outputs(meta)]
    assert parsed["batching"] == [1, 2, 4]


@pytest.mark.parametrize("kind", ["openvino", "onnxruntime"])
def test_graph_runtimes_answer_as_eager_and_fall_back_when_a_voxel_has_more_cameras_than_slots(kind):
    model = _model("mmr_fmm")
    eager = make_runtime(model, runtime="eager", precision="fp32")[0]
    rt = make_runtime(model, runtime=kind, precision="fp32", threads=2)[0]
    assert isinstance(rt, GraphRuntime) and rt.name == kind and rt.precision == "fp32"
    images = _frame(model)
    l2i = _tilted(model, -0.5, 0.8)
    for missing in ([], [1, 4], [0, 1, 2, 3, 4]):
        a = eager.run(images, l2i, _mask(6, missing), True)
        b = rt.run(images, l2i, _mask(6, missing), True)
        assert float((a.labels == b.labels).float().mean()) >= 0.999 and a.reconstructed == b.reconstructed
        assert int((a.confidence.int() - b.confidence.int()).abs().max()) <= 1
    assert rt.fallbacks == 0
    none = rt.run(images, l2i, _mask(6, list(range(6))), False)  # no camera: nothing for the backbone graph
    assert rt.fallbacks == 1 and torch.equal(none.labels, eager.run(images, l2i, _mask(6, list(range(6))), False).labels)
    rt.slots = 1  # as if the graph had one slot: nuScenes voxels in an overlap are seen by two cameras
    c = rt.run(images, l2i, _mask(6, [1, 4]), False)
    assert rt.fallbacks == 2 and torch.equal(c.labels, eager.run(images, l2i, _mask(6, [1, 4]), False).labels)


def test_every_openvino_graph_is_compiled_by_the_processs_one_core(monkeypatch):
    """A Core per graph crashes the process natively once several have come and gone (openvino_core's docs)."""
    import openvino

    core = openvino_core()

    def second_core(*args, **kwargs):
        raise AssertionError("a second openvino.Core was made")

    monkeypatch.setattr(openvino, "Core", second_core)
    model = _model("baseline")
    first = make_runtime(model, runtime="openvino", precision="fp32", threads=2)[0]
    second = make_runtime(model, runtime="openvino", precision="fp32", threads=1)[0]
    assert first.name == second.name == "openvino" and openvino_core() is core


def test_runtime_and_precision_choices():
    assert resolve_runtime("eager", "cpu") == "eager"
    assert resolve_runtime("auto", "cpu") == "auto"  # make_runtime measures (m2occ.model.inference.autoselect)
    with pytest.raises(ConfigError) as err:
        resolve_runtime("tensorrt", "cpu")
    assert err.value.field == "runtime"
    with pytest.raises(ConfigError):
        resolve_runtime("openvino", "cuda")
    assert resolve_precision("fp32") == "fp32" and resolve_precision("bf16") == "bf16"
    for runtime, precision in (("onnxruntime", "bf16"), ("eager", "int8"), ("openvino", "int8")):
        with pytest.raises(ConfigError) as err:  # not computed there / no quantised graph given
            make_runtime(_model("baseline"), runtime=runtime, precision=precision)[0]
        assert err.value.field == "precision"


def test_openvino_bf16_runs_where_the_cpu_computes_bf16_and_is_refused_where_it_does_not():
    model = _model("mmr_fmm")
    if not openvino_bf16_native():  # OpenVINO would emulate it: one clear refusal
        with pytest.raises(ConfigError) as err:
            make_runtime(model, runtime="openvino", precision="bf16", threads=2)[0]
        assert err.value.field == "precision" and "native bf16" in str(err.value)
        assert ("openvino", "bf16") not in runnable_here("cpu", None)
        return
    rt = make_runtime(model, runtime="openvino", precision="bf16", threads=2)[0]
    assert rt.precision == "bf16" and ("openvino", "bf16") in runnable_here("cpu", None)
    eager = make_runtime(model, runtime="eager", precision="fp32")[0]
    images, l2i = _frame(model), _tilted(model, 0.0, 0.0)
    a, b = eager.run(images, l2i, _mask(6, [3]), False), rt.run(images, l2i, _mask(6, [3]), False)
    assert a.reconstructed == b.reconstructed
    assert float((a.labels == b.labels).float().mean()) > 0.8  # rounded, not broken


@pytest.mark.skipif(not os.environ.get("M2OCC_TEST_COMPILE"),
                    reason="inductor compiles for ~3 minutes cold on 2 cores; set M2OCC_TEST_COMPILE=1 to run it "
                    "(m2occ accuracy --candidates compile/fp32 checks compile on the val scenes)")
def test_the_compiled_graph_answers_as_eager():
    model = _model("mmr_fmm")
    eager = make_runtime(model, runtime="eager", precision="fp32")[0]
    rt = make_runtime(model, runtime="compile", precision="fp32")[0]
    assert rt.name == "compile"
    images, l2i = _frame(model), _tilted(model, 0.4, -0.2)
    for missing in ([], [0, 3]):
        a, b = eager.run(images, l2i, _mask(6, missing), False), rt.run(images, l2i, _mask(6, missing), False)
        assert float((a.labels == b.labels).float().mean()) >= 0.999 and a.reconstructed == b.reconstructed


def test_cpu_model_names_family_and_model_of_the_first_processor():
    info = ("processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\nmodel\t\t: 17\nmodel name\t: AMD EPYC\n\n"
            "processor\t: 1\ncpu family\t: 23\nmodel\t\t: 1\nmodel name\t: other\n")
    assert cpu_model(info) == "AMD EPYC (family 25 model 17)"
    assert cpu_model("model name\t: Neoverse\n") == "Neoverse"  # no family line (ARM): the name alone
    assert cpu_model("") != ""  # no cpuinfo: the platform's string


def _surroundocc_tiny() -> M2Occ:
    """tiny's sizes on the paper config's network: caffe ResNet-50 (width 8) with DCNv2 and frozen BN, SurroundOcc's
    lifting, the input padded; the DCN offsets and BN statistics drawn at random so that the graphs carry them."""
    cfg = get_config("tiny").replace(backbone_style="surroundocc", lifting_style="surroundocc", input_fit="pad",
                                     backbone_depth=50, backbone_width=8)
    torch.manual_seed(4)
    model = M2Occ(variant_config(cfg, "mmr_fmm")).eval()
    with torch.no_grad():
        for name, t in model.state_dict().items():
            if "conv_offset" in name:
                t.normal_(0, 0.02 if name.endswith("weight") else 0.5)
            elif name.endswith("running_var"):
                t.uniform_(0.5, 1.5)
            elif name.endswith("running_mean"):
                t.normal_(0, 0.1)
    return model


@pytest.mark.parametrize("kind", ["openvino", "onnxruntime"])
def test_the_paper_networks_dcn_exports_and_runs_as_eager_in_the_graph_runtimes(kind):
    model = _surroundocc_tiny()
    eager = make_runtime(model, runtime="eager", precision="fp32")[0]
    rt = make_runtime(model, runtime=kind, precision="fp32", threads=2)[0]
    images = _frame(model)
    l2i = _tilted(model, -0.3, 0.4)
    for missing in ([], [3], [0, 2, 4]):
        a = eager.run(images, l2i, _mask(6, missing), True)
        b = rt.run(images, l2i, _mask(6, missing), True)
        assert float((a.labels == b.labels).float().mean()) >= 0.999
        assert int((a.confidence.int() - b.confidence.int()).abs().max()) <= 1
    assert rt.fallbacks == 0


def test_an_int8_record_made_before_mmr_was_a_stage_is_refused_not_half_run(tmp_path):
    from m2occ.model.inference.checkpoint import int8_graphs, write_int8_record
    from m2occ.model.inference.runtime import build_runtime

    model = _model("mmr_fmm")
    record = tmp_path / "old.int8.json"
    for stage in ("backbone", "decoder"):
        for suffix in (".xml", ".bin"):
            (tmp_path / f"old.int8.{stage}{suffix}").write_text("graph")
    write_int8_record(record, "0" * 64, "old.safetensors", ("backbone", "decoder"), {})
    assert list(int8_graphs(record)) == ["backbone", "decoder"]  # what the record names, not what exists beside it
    with pytest.raises(ConfigError) as err:
        build_runtime(model, "cpu", "openvino", "int8", 1, record)
    assert err.value.field == "precision" and "['mmr']" in err.value.message


def test_the_shipped_int8_records_name_every_stage_of_their_model():
    from m2occ.model.inference import checkpoint

    for name in ("m2occ-small", "surroundocc-small"):
        ck = REPO / "model" / "checkpoints" / f"{name}.safetensors"
        loaded = checkpoint.load(ck)
        record = checkpoint.int8_for(ck, loaded.sha256)
        assert record is not None, name
        assert tuple(checkpoint.int8_graphs(record)) == stages_of(loaded.model), name


def test_the_runtime_that_serves_specialises_its_graphs_in_the_background_and_answers_meanwhile():
    model = _model("mmr_fmm")
    rt, _ = make_runtime(model, "cpu", "openvino", "fp32", 1)
    images, l2i = _frame(model), _tilted(model, 0.0, 0.0)
    first = rt.run(images, l2i, _mask(6, [3]), False).labels  # dynamic or static graphs: either answers
    assert rt.stages.specialised.wait(120), "the static graphs were never compiled"
    again = rt.run(images, l2i, _mask(6, [3]), False).labels
    assert float((first == again).float().mean()) >= 0.999
    assert "backbone/5" in rt.stages.requests() and "mmr/1" in rt.stages.requests()
    # what the exit waits on: the thread itself, not only its compiles (its end frees its closure, this runtime,
    # which a daemon thread must not do once the interpreter finalises: exit -6)
    threads = [t for t, _ in runtime_module._SPECIALISING]
    assert threads, "the specialising thread is not tracked for the exit"
    wait_for_background_compiles()
    assert not any(t.is_alive() for t in threads)


def test_a_process_that_exits_after_its_graphs_specialised_and_dropped_its_runtime_exits_cleanly():
    """The background thread that ends after the runtime's last other reference is gone frees the runtime itself
    (a daemon thread taking the GIL during finalisation aborts the process): the exit joins it."""
    code = ("from m2occ.model.inference.autoselect import make_runtime; from m2occ.model.network.config import get_config; "
            "from m2occ.model.network.m2occ import M2Occ; "
            "rt, _ = make_runtime(M2Occ(get_config('tiny')).eval(), 'cpu', 'openvino', 'fp32', 1); "
            "done = rt.stages.specialised; del rt; assert done.wait(300); print('specialised')")
    for _ in range(3):  # the race it guards was lost 3 times in 4 before the fix
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=REPO)
        assert out.returncode == 0 and "specialised" in out.stdout, out.stderr[-2000:]


def test_a_process_that_exits_while_its_graphs_are_specialising_exits_cleanly():
    """The interpreter's exit stops the background compile after its current graph and waits for it: a thread
    still inside OpenVINO's compiler at finalisation would abort the process (exit -6)."""
    code = ("from m2occ.model.inference.autoselect import make_runtime; from m2occ.model.network.config import get_config; "
            "from m2occ.model.network.m2occ import M2Occ; "
            "make_runtime(M2Occ(get_config('tiny')).eval(), 'cpu', 'openvino', 'fp32', 1); print('built')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=REPO)
    assert out.returncode == 0 and "built" in out.stdout, out.stderr[-2000:]
