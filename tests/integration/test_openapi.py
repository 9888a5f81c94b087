"""The OpenAPI document is truthful: every $ref resolves, real content types and status codes, and a
bounded, seeded schemathesis run over every operation of a live server finds no failure."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from tests.integration.server_helpers import Server

pytestmark = pytest.mark.timeout(900)


@pytest.fixture(scope="module")
def server(tiny_ckpt):
    with Server(tiny_ckpt) as s:
        yield s


@pytest.fixture(scope="module")
def doc(server):
    return httpx.get(server.url + "/openapi.json", timeout=10).json()


def _refs(node, out: list[str]) -> list[str]:
    if isinstance(node, dict):
        for k, v in node.items():
            if k == "$ref":
                out.append(v)
            else:
                _refs(v, out)
    elif isinstance(node, list):
        for v in node:
            _refs(v, out)
    return out


def test_every_ref_resolves(doc):
    refs = _refs(doc, [])
    assert "#/components/schemas/PredictRequestJSON" in refs and "#/components/schemas/CameraJSON" in refs
    for ref in refs:
        node = doc
        for part in ref.removeprefix("#/").split("/"):
            assert part in node, f"{ref} does not resolve"
            node = node[part]


def test_content_types_and_status_codes_are_the_real_ones(doc, server):
    paths = doc["paths"]
    metrics = paths["/metrics"]["get"]["responses"]["200"]["content"]
    assert list(metrics) == ["text/plain; version=0.0.4; charset=utf-8"]
    assert httpx.get(server.url + "/metrics").headers["content-type"] == "text/plain; version=0.0.4; charset=utf-8"
    predict = paths["/v1/occupancy"]["post"]
    assert set(predict["requestBody"]["content"]) == {"application/json", "multipart/form-data", "application/x-protobuf"}
    assert set(predict["responses"]["200"]["content"]) == {"application/json", "application/x-protobuf"}
    assert {"400", "401", "413", "415", "422", "429", "503", "504"} <= set(predict["responses"])
    assert "Retry-After" in predict["responses"]["429"]["headers"]
    err = predict["responses"]["422"]["content"]["application/json"]["schema"]["$ref"]
    assert err.endswith("/ErrorJSON")
    infer = paths["/v2/models/{name}/infer"]["post"]
    assert infer["responses"]["422"]["content"]["application/json"]["schema"]["$ref"].endswith("/OIPError")
    # what the document says is what the server sends
    r = httpx.post(server.url + "/v1/occupancy", content=b"{}", headers={"content-type": "application/json"})
    assert r.status_code == 422 and set(r.json()) == {"error", "request_id"}
    r = httpx.get(server.url + "/v2/models/nope")
    assert r.status_code == 404 and set(r.json()) == {"error"} and isinstance(r.json()["error"], str)


def test_schemathesis_finds_no_failure(server, tmp_path):
    exe = shutil.which("schemathesis", path=str(Path(sys.executable).parent))
    assert exe, "schemathesis is a test dependency (pyproject.toml [test])"
    # positive_data_acceptance is excluded: a schema-valid string is still not a JPEG, so valid-looking
    # bodies are rightly refused with 422.
    cmd = [exe, "run", server.url + "/openapi.json", "--checks", "all", "--exclude-checks",
           "positive_data_acceptance", "--max-examples", "12", "--generation-deterministic", "--workers", "1",
           "--no-color", "--request-timeout", "60", "--report-dir", str(tmp_path)]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=800, cwd=tmp_path)  # its cache goes there
    print(out.stdout[-3000:])
    assert out.returncode == 0, out.stdout[-6000:] + out.stderr[-2000:]
    assert "passed" in out.stdout and " failed" not in out.stdout.split("SUMMARY")[-1]
