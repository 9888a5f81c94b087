"""ROS 2 /diagnostics in rmw_zenoh's wire format, from the service and the fleet monitor (real Zenoh sessions).

What a ROS 2 subscriber on rmw_zenoh checks is checked here with a plain Zenoh session: the data key and
its type hash (rosbags' RIHS01 of diagnostic_msgs/msg/DiagnosticArray), the attachment (sequence number,
source timestamp, 16-byte gid), the CDR payload (decoded by rosbags), and the liveliness tokens that make
``ros2 node list`` / ``ros2 topic list`` show the node and its publisher.
"""

from __future__ import annotations

import time

import pytest

from m2occ.client import Client, request_from_folder
from m2occ.fleet import ros2
from tests.conftest import SAMPLE_0061
from tests.integration.server_helpers import Server, free_port, wait_for

pytestmark = pytest.mark.timeout(300)


def _collect(session, domain: int = 0) -> list:
    got: list = []
    session.declare_subscriber(ros2.data_key_pattern(domain), lambda s: got.append(
        (str(s.key_expr), s.payload.to_bytes(), s.attachment.to_bytes() if s.attachment is not None else b"")))
    return got


def _tokens(session, domain: int = 0) -> list[str]:
    return [str(r.ok.key_expr) for r in session.liveliness().get(f"{ros2.ADMIN_SPACE}/{domain}/**", timeout=2)
            if r.ok is not None]


def test_the_service_publishes_diagnostics_as_rmw_zenoh_does(tiny_ckpt, zenoh_peer):
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    port = free_port()
    s = Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-ros", "--ros2-diagnostics",
               zenoh=True)
    try:
        sub, _ = zenoh_peer(port)
        got = _collect(sub)
        wait_for(lambda: len(got) >= 2, 15)
        key, payload, att = got[-1]
        assert key == f"0/diagnostics/diagnostic_msgs::msg::dds_::DiagnosticArray_/{ros2.type_hash()}"
        assert ros2.type_hash().startswith("RIHS01_") and len(ros2.type_hash()) == 7 + 64
        assert payload[:4] == b"\x00\x01\x00\x00"  # CDR, little-endian encapsulation
        seq1, ts1, gid1 = ros2.parse_attachment(got[-2][2])
        seq2, ts2, gid2 = ros2.parse_attachment(att)
        assert seq2 == seq1 + 1 and gid1 == gid2 and len(gid2) == 16
        assert abs(ts2 - time.time_ns()) < 30e9 and ts2 > ts1
        status = ros2.decode_array(payload).status[0]
        assert status.name == "m2occ/svc-ros" and status.hardware_id == "svc-ros" and status.level == 0  # OK
        values = {v.key: v.value for v in status.values}
        assert {"model", "sha256", "requests", "errors", "queue_depth", "latency_p50_ms", "latency_p99_ms"} <= set(values)
        # a request without CAM_BACK shows in the last minute's missing views
        with Client(s.url) as c:
            c.predict(request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-r"))

        def counted() -> bool:
            vals = {v.key: v.value for v in ros2.decode_array(got[-1][1]).status[0].values}
            return vals.get("missing_last_minute/CAM_BACK") == "1" and vals["requests"] == "1"

        wait_for(counted, 10)
        # the ROS 2 graph: the node and its /diagnostics publisher, as rmw_zenoh declares them
        tokens = _tokens(sub)
        node = [t for t in tokens if "/NN/" in t]
        pub = [t for t in tokens if "/MP/" in t]
        assert len(node) == 1 and node[0].endswith("/NN/%/%/m2occ_svc_ros")
        assert len(pub) == 1 and pub[0].endswith(
            f"/MP/%/%/m2occ_svc_ros/%diagnostics/diagnostic_msgs::msg::dds_::DiagnosticArray_/{ros2.type_hash()}/"
            f"{ros2.DEFAULT_QOS}")
        zid = node[0].split("/")[2]
        assert pub[0].split("/")[2] == zid and ros2.gid_of(pub[0]) == gid2
        # the tokens go with the process, even killed
        s.proc.kill()
        wait_for(lambda: not [t for t in _tokens(sub) if f"/{zid}/" in t], 15)
    finally:
        s.kill()


def test_domain_and_off_by_default(tiny_ckpt, zenoh_peer):
    port = free_port()
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--ros2-diagnostics", "--ros2-domain", "7",
                zenoh=True):
        sub, _ = zenoh_peer(port)
        got = _collect(sub, 7)
        wait_for(lambda: bool(got), 15)
        assert got[0][0].startswith("7/diagnostics/") and all("/7/" in t for t in _tokens(sub, 7))
    port = free_port()
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-quiet", zenoh=True) as s:
        sub, _ = zenoh_peer(port)
        got = _collect(sub)
        wait_for(lambda: bool(list(sub.liveliness().get("m2occ/svc/svc-quiet/alive", timeout=1))), 15)
        with Client(s.url) as c:
            c.model_info()
        assert not got and not _tokens(sub)  # nothing ROS 2 unless asked for


def test_the_monitor_shows_a_vehicle_losing_cam_back_as_warn_then_error(zenoh_peer):
    import zenoh

    from m2occ.fleet.zenoh import zenoh_config
    from m2occ.monitor.aggregate import FleetState, Thresholds
    from m2occ.monitor.ros2_diag import FleetDiagnostics

    port = free_port()
    listener = zenoh.open(zenoh_config("peer", [], [f"tcp/127.0.0.1:{port}"]))  # the monitor's session
    try:
        sub, _ = zenoh_peer(port)
        got = _collect(sub)
        state = FleetState(Thresholds(window=10, warn_share=0.2, min_frames=5, stale_s=60))
        diag = FleetDiagnostics(listener, state, period_s=0.2)
        try:
            def level() -> int | None:
                if not got:
                    return None
                st = {s.name: s for s in ros2.decode_array(got[-1][1]).status}
                v = st.get("m2occ/fleet/veh-9")
                return None if v is None else v.level

            state.on_frame({"vehicle": "veh-9", "missing": []})
            wait_for(lambda: level() == 0, 10)  # OK
            for _ in range(2):
                state.on_frame({"vehicle": "veh-9", "missing": ["CAM_BACK"]})
            wait_for(lambda: level() == 1, 10)  # WARN: missing in 2 of 3 frames
            for _ in range(10):
                state.on_frame({"vehicle": "veh-9", "missing": ["CAM_BACK"]})
            wait_for(lambda: level() == 2, 10)  # ERROR: missing in every frame of the window
            st = next(s for s in ros2.decode_array(got[-1][1]).status if s.name == "m2occ/fleet/veh-9")
            values = {v.key: v.value for v in st.values}
            assert st.hardware_id == "veh-9" and values["CAM_BACK/missing_now"] == "true"
            assert float(values["CAM_BACK/missing_share"]) == 1.0 and values["CAM_FRONT/missing_now"] == "false"
            assert "CAM_BACK ERROR" in st.message
            assert any(t.endswith("/NN/%/%/m2occ_fleet_monitor") for t in _tokens(sub))
        finally:
            diag.close()
    finally:
        listener.close()


def _message_definitions(root) -> None:
    """The .msg files of DiagnosticArray and its dependencies, written from rosbags' definitions (no network)."""
    from rosbags.typesys import Stores, get_typestore

    text, _ = get_typestore(Stores.ROS2_JAZZY).generate_msgdef(ros2.ROS_TYPE, ros_version=2)
    name = "diagnostic_msgs/DiagnosticArray"
    for i, part in enumerate(text.split("=" * 80 + "\n")):
        body = part
        if i:
            first, body = part.split("\n", 1)
            name = first.removeprefix("MSG: ").strip()
        pkg, msg = name.split("/")
        f = root / pkg / "msg" / f"{msg}.msg"
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(body)


def test_a_third_party_ros2_subscriber_receives_the_service_diagnostics(tiny_ckpt, tmp_path):
    """zenoh-ros2-sdk (a ROS 2-over-Zenoh client, its own type-hash code) subscribes to /diagnostics like a ROS 2 node."""
    pytest.importorskip("zenoh_ros2_sdk", reason="zenoh-ros2-sdk is a test dependency (pyproject.toml [test])")
    from zenoh_ros2_sdk import ROS2Subscriber
    from zenoh_ros2_sdk.message_registry import get_registry

    _message_definitions(tmp_path)
    get_registry(str(tmp_path))
    port = free_port()
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", "--instance", "svc-sdk", "--ros2-diagnostics",
                zenoh=True):
        got: list = []
        sub = ROS2Subscriber("/diagnostics", ros2.ROS_TYPE, got.append, router_ip="127.0.0.1", router_port=port)
        try:
            assert sub.type_hash == ros2.type_hash()  # its own RIHS01 computation agrees with rosbags'
            wait_for(lambda: bool(got), 20)
            status = got[-1].status[0]
            assert status.name == "m2occ/svc-sdk" and status.level == 0
        finally:
            sub.close()
