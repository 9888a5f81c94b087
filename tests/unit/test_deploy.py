"""Deployment files: Kubernetes schemas (offline), commands that match the real CLI, Dockerfile sources."""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import kubernetes_validate
import pytest
import yaml

from m2occ.cli import build_parser

REPO = Path(__file__).resolve().parents[2]
K8S = REPO / "deploy" / "k8s"


def _docs(path: Path) -> list[dict]:
    return [d for d in yaml.safe_load_all(path.read_text()) if d]


def _all() -> dict[str, dict]:
    out = {}
    for p in sorted(K8S.glob("*.yaml")):
        for d in _docs(p):
            out[f"{d['kind']}/{d['metadata']['name']}"] = d
    return out


@pytest.mark.parametrize("path", sorted(K8S.glob("*.yaml")), ids=lambda p: p.name)
def test_manifests_validate_against_the_kubernetes_schemas(path):
    for doc in _docs(path):
        kubernetes_validate.validate(doc, "1.37.0", strict=True)


def _container(obj: dict) -> dict:
    return obj["spec"]["template"]["spec"]["containers"][0]


def test_score_job_matches_m2occ_score():
    job = _all()["Job/m2occ-score"]
    spec = job["spec"]
    assert spec["completionMode"] == "Indexed"
    c = _container(job)
    args = build_parser().parse_args(c["args"])
    assert args.command == "score" and args.shard == ""  # the shard comes from the environment
    env = {e["name"]: e.get("value") for e in c["env"]}
    assert int(env["M2OCC_SHARDS"]) == spec["completions"]
    mounts = {m["mountPath"] for m in c["volumeMounts"]}
    assert args.data in mounts and args.out.startswith("/results")
    merge = _all()["Job/m2occ-score-merge"]
    margs = build_parser().parse_args(_container(merge)["args"])
    assert margs.command == "score-merge" and margs.out == args.out


def test_deployment_probes_ports_and_drain():
    from m2occ.service.app import create_app
    from m2occ.service.engine import Engine
    from m2occ.service.settings import Settings

    dep = _all()["Deployment/m2occ"]
    c = _container(dep)
    args = build_parser().parse_args(c["args"])
    assert args.command == "serve"
    from m2occ.service.settings import settings_from_args

    settings = settings_from_args(args)
    routes = set(create_app(Engine(Settings())).openapi()["paths"])
    assert c["readinessProbe"]["httpGet"]["path"] == "/readyz" and "/readyz" in routes
    assert c["livenessProbe"]["httpGet"]["path"] == "/healthz" and "/healthz" in routes
    assert dep["spec"]["template"]["spec"]["terminationGracePeriodSeconds"] > settings.drain_seconds
    ports = {p["name"]: p["containerPort"] for p in c["ports"]}
    assert ports == {"http": Settings().http_port, "grpc": Settings().grpc_port}
    svc = _all()["Service/m2occ"]
    assert {p["name"] for p in svc["spec"]["ports"]} == {"http", "grpc"}
    env = {e["name"] for e in c["env"]} | set(_all()["ConfigMap/m2occ-zenoh"]["data"])
    known = {"M2OCC_" + name.upper() for name in Settings.model_fields}
    for name in env:
        if name.startswith("M2OCC_") and name != "M2OCC_SHARDS":
            assert name in known, f"{name} is not a setting of m2occ serve"


def test_dockerfile_sources_exist_and_entrypoint():
    text = (REPO / "deploy" / "Dockerfile").read_text()
    let_through = {line[1:] for line in (REPO / ".dockerignore").read_text().splitlines() if line.startswith("!")}
    for line in text.splitlines():
        m = re.match(r"COPY (?!--from)(.+) \S+$", line)
        if m:
            for src in shlex.split(m.group(1)):
                assert (REPO / src).exists(), src
                assert src.rstrip("/") in let_through, f"{src} is left out of the build context by .dockerignore"
    assert 'ENTRYPOINT ["m2occ"]' in text and "/healthz" in text and "USER 10001" in text
    assert (REPO / "model" / "checkpoints" / "manifest.json").is_file(), "the image ships the default model"
    # one image for compose and Kubernetes: the tag compose builds is the one the manifests run
    services = yaml.safe_load((REPO / "deploy" / "compose.yaml").read_text())["services"]
    assert services["m2occ-a"]["build"] == {"context": "..", "dockerfile": "deploy/Dockerfile"}
    tag = services["m2occ-a"]["image"]
    for name in ("Deployment/m2occ", "Job/m2occ-score"):
        assert _container(_all()[name])["image"] == tag, name
    assert "ARG BASE=python:3.11-slim" in text and "ARG TORCH_INDEX=https://download.pytorch.org/whl/cpu" in text


def test_the_wheel_the_image_installs_carries_the_shipped_model(tmp_path):
    """What the image's ``pip wheel .`` packs: every shipped checkpoint file (weights, config, int8 graph and its
    record, accuracy records, manifest), so a container serves and picks its runtime as the host does."""
    import zipfile

    # setuptools' build folder in tmp_path (DIST_EXTRA_CONFIG), not the work tree: a stale build/lib there would
    # put files in the wheel that the sources no longer have
    (tmp_path / "build.cfg").write_text(f"[build]\nbuild_base = {tmp_path / 'build'}\n")
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                          "--wheel-dir", str(tmp_path), str(REPO)], capture_output=True, text=True,
                         env={**os.environ, "DIST_EXTRA_CONFIG": str(tmp_path / "build.cfg")})
    assert out.returncode == 0, out.stderr[-2000:]
    wheel = next(tmp_path.glob("m2occ-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = subprocess.run(["git", "ls-files", "model/checkpoints", "model/rigs"], cwd=REPO, capture_output=True,
                             text=True).stdout.split()
    assert shipped and "model/checkpoints/manifest.json" in shipped
    assert {n.split('/')[0] for n in names if '.dist-info/' not in n} == {'m2occ'}  # one import root
    missing = [f for f in shipped if f"m2occ/{f}" not in names]  # model/ is installed as m2occ.model
    assert not missing, f"not in the wheel (pyproject [tool.setuptools.package-data]): {missing}"


def test_compose_commands_parse():
    comp = yaml.safe_load((REPO / "deploy" / "compose.yaml").read_text())
    for name in ("m2occ-a", "m2occ-b", "monitor"):
        args = build_parser().parse_args(comp["services"][name]["command"])
        assert args.command in ("serve", "monitor")
    assert (REPO / "deploy" / "zenoh" / "router.py").is_file()


def test_training_job_is_torchrun_over_an_indexed_job():
    job = _all()["Job/m2occ-train"]
    svc = _all()["Service/m2occ-train"]
    spec = job["spec"]
    assert spec["completionMode"] == "Indexed" and spec["completions"] == spec["parallelism"]
    pod = spec["template"]["spec"]
    assert pod["subdomain"] == svc["metadata"]["name"] and svc["spec"]["clusterIP"] == "None"
    c = _container(job)
    assert c["command"] == ["torchrun"] and c["args"][0].endswith("/m2occ")
    args = build_parser().parse_args(c["args"][1:])
    assert args.command == "train" and args.device == "cuda" and args.config == "paper"
    env = {e["name"]: e for e in c["env"]}
    nodes, per_node = int(env["PET_NNODES"]["value"]), int(env["PET_NPROC_PER_NODE"]["value"])
    assert nodes == spec["completions"] and args.batch_size % (nodes * per_node) == 0
    assert env["PET_MASTER_ADDR"]["value"] == f"{job['metadata']['name']}-0.{svc['metadata']['name']}"
    assert "job-completion-index" in env["PET_NODE_RANK"]["valueFrom"]["fieldRef"]["fieldPath"]
    assert int(c["resources"]["limits"]["nvidia.com/gpu"]) == per_node
    claims = {v["persistentVolumeClaim"]["claimName"] for v in pod["volumes"] if "persistentVolumeClaim" in v}
    assert claims <= set(n.split("/")[1] for n in _all() if n.startswith("PersistentVolumeClaim/"))


def test_compose_runs_prometheus_alertmanager_and_grafana_on_the_shipped_files(tmp_path):
    from m2occ.monitor.alerts import AlertSettings

    deploy = REPO / "deploy"
    services = yaml.safe_load((deploy / "compose.yaml").read_text())["services"]
    for name in ("prometheus", "alertmanager", "grafana"):
        for volume in services[name]["volumes"]:
            assert (deploy / volume.split(":")[0]).exists(), volume  # every mounted file is in the repo
    prom = yaml.safe_load((deploy / "prometheus" / "prometheus.yml").read_text())
    jobs = {j["job_name"]: j["static_configs"][0]["targets"] for j in prom["scrape_configs"]}
    settings = AlertSettings()  # the rules select these jobs: the scrape config must name them so
    instances = [f"{name}:{services[name]['expose'][0]}" for name in ("m2occ-a", "m2occ-b")]
    monitor = f"monitor:{services['monitor']['ports'][0].split(':')[-1]}"
    stats = f"balancer:{services['balancer']['ports'][2].split(':')[-1]}"
    assert jobs == {settings.service_job: instances, settings.monitor_job: [monitor], "haproxy": [stats]}
    mounted_rules = next(v for v in services["prometheus"]["volumes"] if v.startswith("./prometheus/alerts.yml"))
    assert prom["rule_files"] == [mounted_rules.split(":")[1]]
    grafana = services["grafana"]["volumes"]
    assert "./grafana/dashboards:/var/lib/grafana/dashboards:ro" in grafana
    provider = yaml.safe_load((deploy / "grafana" / "provisioning" / "dashboards" / "m2occ.yml").read_text())
    assert provider["providers"][0]["options"]["path"] == "/var/lib/grafana/dashboards"


def test_compose_balances_its_instances_with_the_shipped_haproxy_config():
    services = yaml.safe_load((REPO / "deploy" / "compose.yaml").read_text())["services"]
    lb = services["balancer"]
    assert "./haproxy/haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro" in lb["volumes"]
    cfg = (REPO / "deploy" / "haproxy" / "haproxy.cfg").read_text()
    # the configuration's defaults (what compose runs) name exactly the compose instances and their ports
    named = set(re.findall(r'"\$\{M2OCC_[AB]_(?:REST|GRPC)-([\w-]+:\d+)\}"', cfg))
    assert named == {f"{n}:{p}" for n in ("m2occ-a", "m2occ-b") for p in services[n]["expose"]}
    bound = set(re.findall(r'bind "\$\{M2OCC_LB_\w+-:(\d+)\}"', cfg))
    assert bound == {p.split(":")[-1] for p in lb["ports"]}
    assert all("ports" not in services[n] for n in ("m2occ-a", "m2occ-b"))  # clients reach them through it only


@pytest.mark.skipif(shutil.which("haproxy") is None, reason="Debian's haproxy is missing (scripts/setup.sh installs it)")
def test_haproxy_accepts_the_shipped_config():
    out = subprocess.run(["haproxy", "-c", "-f", str(REPO / "deploy" / "haproxy" / "haproxy.cfg")], capture_output=True,
                         text=True, env={**os.environ, **{f"M2OCC_{n}_{k}": f"127.0.0.1:{i + 1}" for i, (n, k) in
                                                          enumerate((n, k) for n in "AB" for k in ("REST", "GRPC"))},
                                         "M2OCC_A_REST_PORT": "1", "M2OCC_B_REST_PORT": "3"})
    assert out.returncode == 0 and "Configuration file is valid" in out.stdout + out.stderr, out.stdout + out.stderr


@pytest.mark.skipif(shutil.which("promtool") is None or shutil.which("amtool") is None,
                    reason="promtool / amtool (Debian's prometheus, prometheus-alertmanager) are not installed; "
                           "scripts/setup.sh installs them as root")
def test_prometheus_and_alertmanager_accept_the_compose_configs(tmp_path):
    deploy = REPO / "deploy"
    prom = (deploy / "prometheus" / "prometheus.yml").read_text()
    (tmp_path / "prometheus.yml").write_text(prom.replace("/etc/prometheus/alerts.yml",
                                                          str(deploy / "prometheus" / "alerts.yml")))
    out = subprocess.run(["promtool", "check", "config", str(tmp_path / "prometheus.yml")], capture_output=True, text=True)
    assert out.returncode == 0 and "11 rules found" in out.stdout, out.stdout + out.stderr
    am = subprocess.run(["amtool", "check-config", str(deploy / "alertmanager" / "alertmanager.yml")],
                        capture_output=True, text=True)
    assert am.returncode == 0, am.stdout + am.stderr


def test_the_shipped_router_config_holds_what_zenoh_acl_writes_and_the_configmap_the_same_file():
    from m2occ.cli import main as m2occ
    from m2occ.monitor.zenoh_acl import recorded_command

    router = REPO / "deploy" / "zenoh" / "router.json5"
    text = router.read_text()
    args = recorded_command(text)
    assert args[:3] == ["--instances", "m2occ-a", "m2occ-b"] and "--monitors" in args
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert m2occ(["zenoh-acl", *args]) == 0
    assert out.getvalue() in text  # never edited by hand: the block is exactly what the command writes
    import zenoh

    conf = zenoh.Config.from_json5(text)
    acl = json.loads(conf.get_json("access_control"))
    assert acl["enabled"] is True and acl["default_permission"] == "deny"
    assert json.loads(conf.get_json("transport/link/protocols")) == ["tls"]
    assert json.loads(conf.get_json("transport/link/tls/enable_mtls")) is True
    assert _all()["ConfigMap/m2occ-zenoh"]["data"]["router.json5"] == text


def test_no_shipped_deployment_file_names_a_plain_zenoh_endpoint():
    files = [*REPO.glob("deploy/**/*.yaml"), *REPO.glob("deploy/**/*.yml"), *REPO.glob("deploy/**/*.json5")]
    assert len(files) > 5
    for f in files:
        plain = re.findall(r"\b(?:tcp|udp)/[\w.\-\[\]:]+", f.read_text())
        assert not plain, f"{f.relative_to(REPO)} names plain Zenoh endpoints {plain}"
    comp = yaml.safe_load((REPO / "deploy" / "compose.yaml").read_text())["services"]
    for name in ("m2occ-a", "m2occ-b"):
        env = comp[name]["environment"]
        assert {"M2OCC_ZENOH_TLS_ROOT_CA", "M2OCC_ZENOH_TLS_CERT", "M2OCC_ZENOH_TLS_KEY"} <= set(env), name
    cm = _all()["ConfigMap/m2occ-zenoh"]["data"]
    assert cm["M2OCC_ZENOH_CONNECT"].startswith("tls/") and cm["M2OCC_ZENOH_TLS_CERT"].startswith("/zenoh-tls/")


def test_zenoh_acl_refuses_what_would_make_a_wrong_block(tmp_path, capsys):
    from m2occ.cli import main as m2occ

    assert m2occ(["zenoh-acl"]) == 2  # no role at all
    assert m2occ(["zenoh-acl", "--instances", "a", "--monitors", "a"]) == 2  # one certificate, two roles
    assert "one role per certificate" in capsys.readouterr().err
    cfg = tmp_path / "router.json5"
    cfg.write_text("{ mode: \"router\" }\n")
    assert m2occ(["zenoh-acl", "--instances", "a", "--write", str(cfg)]) == 2  # no marker lines: nothing written
    assert cfg.read_text() == "{ mode: \"router\" }\n"
    cfg.write_text("{\n  // m2occ zenoh-acl: begin\n  // m2occ zenoh-acl: end\n}\n")
    assert m2occ(["zenoh-acl", "--instances", "a", "--monitors", "b", "--write", str(cfg)]) == 0
    import zenoh

    acl = json.loads(zenoh.Config.from_json5(cfg.read_text()).get_json("access_control"))
    assert [s["cert_common_names"] for s in acl["subjects"]] == [["a"], ["b"]]


def test_each_instance_certificate_speaks_only_as_its_own_instance():
    from m2occ.monitor.zenoh_acl import access_control

    acl = access_control("m2occ", {"instance": ["m2occ-a", "pool:m2occ-serve-$*"], "monitor": ["mon"]})
    by_id = {r["id"]: r for r in acl["rules"]}
    sends = by_id["instance-0-sends"]["key_exprs"]
    assert "m2occ/fleet/frames/*/m2occ-a" in sends and "m2occ/svc/m2occ-a/alive" in sends
    assert not [k for k in sends if "m2occ-serve" in k or k.endswith("/*/*")]  # nothing of another instance
    assert "m2occ/fleet/frames/*/m2occ-serve-$*" in by_id["instance-1-sends"]["key_exprs"]
    assert {s["id"]: s["cert_common_names"] for s in acl["subjects"]} == {
        "instance-0": ["m2occ-a"], "instance-1": ["pool"], "monitor": ["mon"]}
    assert {p["id"]: p["subjects"] for p in acl["policies"]}["instance-1"] == ["instance-1"]
    # a monitor declares subscriptions and queries only: no token, no queryable, no put under the prefix
    asks = by_id["monitor-asks"]["messages"]
    assert "liveliness_token" not in asks and "put" not in asks and "declare_queryable" not in asks


def test_zenoh_acl_refuses_an_instance_id_that_is_not_a_key_chunk(capsys):
    from m2occ.cli import main as m2occ

    assert m2occ(["zenoh-acl", "--instances", "a/b"]) == 2
    assert m2occ(["zenoh-acl", "--instances", "with space"]) == 2  # a name that is no key chunk needs CN:PATTERN
    assert m2occ(["zenoh-acl", "--instances", "a", "a:x-$*"]) == 2  # one certificate, two identities
    err = capsys.readouterr().err
    assert "'a/b'" in err and "CN:PATTERN" in err and "one role per certificate" in err
    assert m2occ(["zenoh-acl", "--instances", "with space:svc-$*"]) == 0


def test_make_certs_names_its_ca_makes_role_less_certificates_and_hints_only_the_roles_asked(tmp_path):
    from cryptography import x509

    make = REPO / "deploy" / "zenoh" / "make_certs.py"
    out = subprocess.run([sys.executable, str(make), str(tmp_path / "a"), "--router", "localhost", "--ca-name",
                          "fleet-eu CA", "--instances", "m2occ-a", "--no-role", "guest"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    ca = x509.load_pem_x509_certificate((tmp_path / "a" / "ca.pem").read_bytes())
    assert ca.subject.rfc4514_string() == "CN=fleet-eu CA" and (tmp_path / "a" / "guest.pem").is_file()
    hint = next(x for x in out.stdout.splitlines() if x.startswith("next:"))
    assert "--instances m2occ-a" in hint and "guest" not in hint
    none = subprocess.run([sys.executable, str(make), str(tmp_path / "b"), "--router", "localhost", "--no-role", "x"],
                          capture_output=True, text=True)
    assert none.returncode == 0 and "next:" not in none.stdout  # no role asked: no zenoh-acl to propose
