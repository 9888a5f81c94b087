"""The root ``m2occ`` command: lazy subcommands from every installed part, help, and one-line user errors."""

import os
import re
import subprocess
import sys
import tomllib
from importlib.metadata import entry_points
from pathlib import Path

import pytest

from m2occ.cli import COMMANDS, build_parser, main

REPO = Path(__file__).resolve().parents[2]
EXPECTED = {"accuracy", "alert-rules", "convert", "eval", "export", "fleet-sim", "info", "monitor", "predict", "render",
            "score", "score-merge", "serve", "synth", "train", "zenoh-acl"}


def _run(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "m2occ.cli", *args], capture_output=True, text=True,
                          env={**os.environ, **(env or {})}, timeout=120)


def test_every_part_registers_its_subcommands():
    names = {ep.name for ep in entry_points(group=COMMANDS)}
    assert names == EXPECTED
    owners = {ep.name: ".".join(ep.value.split(":")[0].split(".")[:2]) for ep in entry_points(group=COMMANDS)}
    assert owners["predict"] == "m2occ.client" and owners["monitor"] == owners["fleet-sim"] == "m2occ.monitor"
    assert owners["zenoh-acl"] == "m2occ.monitor"
    assert owners["serve"] == "m2occ.service" and owners["train"] == "m2occ.model"


def test_top_level_help_lists_subcommands():
    out = _run("--help")
    assert out.returncode == 0
    for name in EXPECTED:
        assert name in out.stdout


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_every_subcommand_has_help(name):
    out = _run(name, "--help")
    assert out.returncode == 0, out.stderr
    assert "usage: m2occ " + name in out.stdout
    assert len(out.stdout.splitlines()) > 3


def test_predict_needs_no_torch():
    """The SDK's command imports no torch (pip install m2occ-client alone gives a working m2occ predict)."""
    code = ("import sys; sys.modules['torch'] = None; from m2occ.cli import main; "
            "sys.exit(main(['predict', '--server', 'http://127.0.0.1:9', '--folder', '/nonexistent']))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2, out.stderr
    assert out.stderr.strip() == "m2occ predict: --folder: /nonexistent: no such folder"


@pytest.mark.parametrize(("args", "env", "expected"), [
    (["info", "--config", "tiny"], {"M2OCC_HTTP_PORT": "abc"}, "m2occ info: M2OCC_HTTP_PORT: Input should be a valid integer"),
    (["serve"], {"M2OCC_QUEUE_SIZE": "0"}, "m2occ serve: M2OCC_QUEUE_SIZE: Input should be greater than or equal to 1"),
    (["serve", "--zenoh-mode", "client", "--grpc-port", "70000"], {}, "m2occ serve: --grpc-port: Input should be less"),
    (["serve"], {"M2OCC_LOG_LEVEL": "loud"}, "m2occ serve: M2OCC_LOG_LEVEL: Input should be"),
    (["score", "--data", "/nonexistent", "--out", "/tmp/x"], {}, "m2occ score: --data: /nonexistent: no infos_val.pkl"),
    (["eval", "--checkpoint", "/nonexistent.safetensors", "--data", ".", "--out", "/tmp/x"], {},
     "m2occ eval: --checkpoint: /nonexistent.safetensors: no such file"),
    (["train", "--data", "/nonexistent", "--out", "/tmp/x"], {}, "m2occ train: --data: /nonexistent: no infos_train.pkl"),
    (["render", "--grid", "/nonexistent.npy"], {}, "m2occ render: --grid: /nonexistent.npy: no such file"),
    (["convert", "surroundocc", "/nonexistent.pth", "--out", "/tmp/x.safetensors"], {},
     "m2occ convert: checkpoint: /nonexistent.pth: no such file"),
    (["convert", "surroundocc", "/nonexistent.pth", "--out", "/tmp/x.pt"], {}, "m2occ convert: --out: /tmp/x.pt: must end"),
    (["train", "--config", "huge", "--data", ".", "--out", "/tmp/x"], {}, "m2occ train: config: unknown config 'huge'"),
    (["serve", "--no-zenoh"], {"OTEL_EXPORTER_OTLP_ENDPOINT": "http://127.0.0.1:9", "OTEL_EXPORTER_OTLP_PROTOCOL": "http/json"},
     "m2occ serve: OTEL_EXPORTER_OTLP_PROTOCOL: 'http/json' is not supported"),
    (["monitor", "--shard", "2/2"], {}, "m2occ monitor: --shard: '2/2': want i/n with 0 <= i < n <= --partitions (16)"),
    (["monitor", "--shard", "first"], {}, "m2occ monitor: --shard: 'first': want i/n"),
    (["monitor", "--partitions", "0"], {}, "m2occ monitor: --partitions: must be in 1..1024"),
    (["serve", "--events-partitions", "0"], {}, "m2occ serve: --events-partitions: Input should be greater"),
])
def test_user_errors_are_one_line_and_exit_2(args, env, expected):
    out = _run(*args, env=env)
    assert out.returncode == 2, (out.stdout, out.stderr)
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(expected), out.stderr
    assert "Traceback" not in out.stderr


def test_info_prints_parameter_count(capsys):
    assert main(["info", "--config", "tiny"]) == 0
    assert "M parameters" in capsys.readouterr().out


def test_choices_come_from_the_code():
    from m2occ.model.network.config import CONFIGS, PROTOCOLS, VARIANTS
    from m2occ.proto.codec import ENCODINGS

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command").choices

    def choices(cmd: str, dest: str) -> list:
        return list(next(a for a in sub[cmd]._actions if a.dest == dest).choices)

    assert choices("train", "variant") == list(VARIANTS)
    assert sorted(choices("info", "config")) == sorted(CONFIGS)  # train and convert also take a config .json
    assert choices("eval", "protocol") == list(PROTOCOLS)
    assert choices("predict", "encoding") == list(ENCODINGS)


def test_import_contracts_cover_every_model_module():
    """service/ may import m2occ.model.predictor, .config and .errors only: every other module and room is listed."""
    cfg = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"]
    contract = next(c for c in cfg if c.get("source_modules") == ["m2occ.service"])
    mods = {p.stem for p in (REPO / "model").glob("*.py")} | {p.name for p in (REPO / "model").iterdir() if p.is_dir()
                                                                and (p / "__init__.py").is_file()}
    allowed = {"__init__", "predictor", "config", "errors"}
    assert {f"m2occ.model.{m}" for m in mods - allowed} == set(contract["forbidden_modules"])


STABLE_PATHS = {"predictor", "config", "rig", "metrics"}  # the stable surface of docs/architecture.md, re-exported


def test_every_room_of_model_is_a_layer_and_its_top_holds_only_errors_commands_and_the_stable_paths():
    cfg = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"]
    layers = next(c for c in cfg if c["type"] == "layers" and c.get("containers") == ["m2occ.model"])["layers"]
    named = {name.strip() for layer in layers for name in layer.split("|")}
    model = REPO / "model"
    rooms = {p.name for p in model.iterdir() if (p / "__init__.py").is_file()}
    top = {p.stem for p in model.glob("*.py")}
    assert named == rooms | top - {"__init__"}
    assert 3 <= len(rooms) <= 6 and top == {"__init__", "commands", "errors"} | STABLE_PATHS, (rooms, top)
    for name in STABLE_PATHS:  # re-exports only: the code lives in a room
        source = (model / f"{name}.py").read_text()
        assert not re.search(r"^(def|class) ", source, re.M), name


def test_the_stable_paths_of_design_name_the_rooms_objects():
    import m2occ.model.network.m2occ
    import m2occ.model.network.rig
    from m2occ.model.config import get_config
    from m2occ.model.metrics import OccupancyMetrics
    from m2occ.model.network import M2Occ
    from m2occ.model.network.metrics import OccupancyMetrics as RoomMetrics
    from m2occ.model.predictor import Predictor
    from m2occ.model.rig import Rig

    assert M2Occ is m2occ.model.network.m2occ.M2Occ and Rig is m2occ.model.network.rig.Rig and OccupancyMetrics is RoomMetrics
    assert Predictor.__module__ == "m2occ.model.inference.predictor" and get_config("tiny").grid_size == (40, 40, 4)


@pytest.mark.parametrize("command", [["serve", "--no-zenoh"], ["monitor", "--no-tui", "--http-port", "0"]])
def test_a_bad_ros_domain_id_is_refused_alike_by_the_service_and_the_monitor(command):
    out = _run(*command, env={"ROS_DOMAIN_ID": "seven"})
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "ROS_DOMAIN_ID" in lines[0] and "seven" in lines[0], out.stderr
