"""The fleet as ROS 2 ``/diagnostics`` (``m2occ monitor --ros2-diagnostics``), in rmw_zenoh's wire format.

Once a second, one ``DiagnosticStatus`` per vehicle on the monitor's Zenoh session: name
``m2occ/fleet/<vehicle>``, hardware_id the vehicle, the level the monitor's page shows (OK / WARN / ERROR /
STALE), and per camera two values: ``<CAM>/missing_share`` (share of the window's frames without it) and
``<CAM>/missing_now``. So ``ros2 topic echo /diagnostics`` and rqt_robot_monitor show the same picture as
the web page. The wire details are ``m2occ.fleet.ros2``'s.
"""

from __future__ import annotations

import threading

from m2occ.fleet.ros2 import DiagnosticsPublisher, Status
from m2occ.monitor.aggregate import FleetState


def fleet_statuses(snapshot: dict) -> list[Status]:
    out = []
    for vid, v in snapshot["vehicles"].items():
        values: dict[str, str] = {"frames_in_window": str(v["frames_in_window"]), "fps": str(v["fps"])}
        missing = []
        for cam, c in v["cameras"].items():
            values[f"{cam}/missing_share"] = f"{c['share']:.3f}"
            values[f"{cam}/missing_now"] = "true" if c["missing_now"] else "false"
            if c["level"] != "OK":
                missing.append(f"{cam} {c['level']}")
        message = "stale: no frame for {:.0f} s".format(v["last_seen_s_ago"]) if v["level"] == "STALE" else (
            ", ".join(missing) or "all cameras present")
        out.append(Status(f"m2occ/fleet/{vid}", vid, v["level"], message, values))
    return out


class FleetDiagnostics:
    """A thread publishing the fleet's DiagnosticArray every ``period_s`` on ``session``."""

    def __init__(self, session, state: FleetState, domain: int = 0, period_s: float = 1.0,
                 node: str = "m2occ_fleet_monitor") -> None:
        self.publisher = DiagnosticsPublisher(session, node, domain)
        self.state = state
        self.period_s = period_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="m2occ-ros2-diagnostics", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.wait(self.period_s):
            statuses = fleet_statuses(self.state.snapshot())
            if statuses:
                self.publisher.publish(statuses)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(5)
        self.publisher.close()
