"""Live terminal table (rich) of the fleet aggregate: the ``TABLE_VEHICLES`` worst vehicles, every level counted."""

from __future__ import annotations

from rich.table import Table

from m2occ.monitor.aggregate import NUSCENES_CAMERAS, FleetState

TABLE_VEHICLES = 40  # rows a terminal shows; the caption counts the rest
_STYLE = {"OK": "green", "WARN": "yellow", "ERROR": "bold red", "STALE": "dim"}


def _short(cam: str) -> str:
    return cam.replace("CAM_", "").replace("FRONT", "F").replace("BACK", "B").replace("LEFT", "L").replace("RIGHT", "R")


def fleet_table(state: FleetState) -> Table:
    snap = state.snapshot(limit=TABLE_VEHICLES)
    cams = list(NUSCENES_CAMERAS)
    for v in snap["vehicles"].values():
        cams += [c for c in v["cameras"] if c not in cams]
    t = Table(title="M²-Occ fleet — camera missing share over the last frames", expand=False)
    t.add_column("vehicle")
    t.add_column("level")
    t.add_column("frames")
    t.add_column("seen")
    for c in cams:
        t.add_column(_short(c), justify="right")
    for vid, v in snap["vehicles"].items():
        cells = []
        for c in cams:
            info = v["cameras"].get(c)
            if info is None:
                cells.append("")
                continue
            lvl = "STALE" if v["level"] == "STALE" else info["level"]
            cells.append(f"[{_STYLE[lvl]}]{100 * info['share']:.0f}%[/]")
        t.add_row(vid, f"[{_STYLE[v['level']]}]{v['level']}[/]", str(v["frames_total"]), f"{v['last_seen_s_ago']:.0f}s",
                  *cells)
    up = [f"{'[green]up' if i['up'] else '[red]down'}[/] {iid} ({i['level']})" for iid, i in snap["instances"].items()]
    d = snap.get("delivery", {})
    summary = snap["summary"]
    more = summary["vehicles"] - summary["shown"]
    t.caption = ((f"{more} more vehicles (" + ", ".join(f"{n} {lvl}" for lvl, n in summary["levels"].items()) + ") · "
                  if more else "") + "instances: " + (", ".join(up) if up else "none seen")
                 + f" · recovered {d.get('recovered', 0)}, lost {d.get('lost', 0)}")
    return t
