"""A stopped server is gone in seconds: after its ``stopped`` line the process ends (m2occ.cli.run), exit 0.

One real ``m2occ serve`` per runtime ``auto`` can pick on this machine (eager, OpenVINO, ONNX Runtime), each after a
served request, so that the runtime's native objects exist when SIGTERM comes. The bound (5 s after the ``stopped``
line) is generous against this machine's noise; before the process ended itself it took 13-100 s there.
"""

from __future__ import annotations

import signal
import subprocess
import sys

import httpx
import pytest

from tests.integration.server_helpers import Server, wait_for


@pytest.fixture(scope="module")
def sample_json(sample_req):
    from m2occ.client.request import to_json

    return to_json(sample_req)


def _stopped(s: Server) -> bool:
    return any('"stopped"' in line or " stopped" in line for line in s.stderr_lines)


@pytest.mark.parametrize("runtime", ["eager", "openvino", "onnxruntime"])
def test_the_process_ends_within_seconds_of_its_stopped_line_with_exit_0(tiny_ckpt, sample_json, runtime, tmp_path):
    env = {"M2OCC_RUNTIME": runtime, "M2OCC_PRECISION": "fp32", "M2OCC_CACHE_DIR": str(tmp_path / "cache")}
    with Server(tiny_ckpt, env=env) as s:
        assert httpx.get(s.url + "/v1/model").json()["runtime"] == runtime
        r = httpx.post(s.url + "/v1/occupancy", json=sample_json, timeout=60)
        assert r.status_code == 200
        s.proc.send_signal(signal.SIGTERM)
        wait_for(lambda: _stopped(s) or s.proc.poll() is not None, 60)
        assert _stopped(s), "".join(s.stderr_lines)[-2000:]
        try:
            code = s.proc.wait(5)
        except subprocess.TimeoutExpired:
            pytest.fail(f"{runtime}: the process was still alive 5 s after its stopped line")
        assert code == 0, "".join(s.stderr_lines)[-2000:]


def test_in_process_main_returns_and_the_console_script_ends_with_the_commands_status(tmp_path):
    from m2occ.cli import main

    assert main(["info", "--config", "tiny"]) == 0  # in-process: it returns, and this process goes on
    # serve asks to end promptly; a refusal to start still ends with its own status
    out = subprocess.run([sys.executable, "-m", "m2occ.cli", "serve", "--no-zenoh", "--checkpoint",
                          str(tmp_path / "none.safetensors")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and ("refusing to start" in out.stderr or "no such file" in out.stderr), out.stderr


def test_the_monitor_ends_with_exit_0_soon_after_sigterm(tmp_path):
    from tests.integration.server_helpers import free_port, start_monitor

    proc = start_monitor(free_port(), free_port(), tmp_path / "monitor.log")
    try:
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(20) == 0, (tmp_path / "monitor.log").read_text()[-2000:]
    finally:
        if proc.poll() is None:
            proc.kill()
