"""The Foxglove / Lichtblick layout of an M²-Occ recording or live instance, as code: writes layout.json beside it.

``python deploy/foxglove/layout.py`` writes ``deploy/foxglove/layout.json``; ``--check`` exits 1 when the file
differs from what this script makes (a test runs it). The layout is the classic one (``configById`` + a mosaic
``layout``), which Foxglove imports and Lichtblick opens as it is: the six camera images on top (each with its
calibration), below them the 3D panel (the predicted grid in the class colours, the cameras' frustums and status
labels, a metre grid; the ground truth is a topic to switch on) and the view statuses as raw messages. Every topic
comes from ``m2occ.viz.foxglove``, so the layout names what the recordings and the live viewer hold.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from m2occ.viz.foxglove import (
    GRID_TOPIC,
    GROUND_TRUTH_TOPIC,
    LABELS_TOPIC,
    LIDAR_FRAME,
    VIEWS_TOPIC,
    calibration_topic,
    image_topic,
)

OUT = Path(__file__).with_name("layout.json")
# image panels in the rig's picture order: the front row left to right, then the back row as seen from behind
FRONT_ROW = ("CAM_FRONT_LEFT", "CAM_FRONT", "CAM_FRONT_RIGHT")
BACK_ROW = ("CAM_BACK_RIGHT", "CAM_BACK", "CAM_BACK_LEFT")


def _split(direction: str, first: object, second: object, percent: float) -> dict:
    return {"direction": direction, "first": first, "second": second, "splitPercentage": percent}


def _row(ids: list[str]) -> object:
    """Panels side by side in equal widths (a mosaic is binary: nested splits)."""
    if len(ids) == 1:
        return ids[0]
    return _split("row", ids[0], _row(ids[1:]), 100.0 / len(ids))


def layout() -> dict:
    cams = [*FRONT_ROW, *BACK_ROW]
    config: dict[str, dict] = {}
    for c in cams:
        config[f"Image!{c}"] = {"imageMode": {"imageTopic": image_topic(c), "calibrationTopic": calibration_topic(c)}}
    topics = {GRID_TOPIC: {"visible": True, "colorMode": "rgba-fields"},
              GROUND_TRUTH_TOPIC: {"visible": False, "colorMode": "rgba-fields"},
              LABELS_TOPIC: {"visible": True}}
    topics |= {calibration_topic(c): {"visible": True, "distance": 2.0} for c in cams}
    config["3D!occupancy"] = {
        "cameraState": {"distance": 70.0, "perspective": True, "phi": 45.0, "thetaOffset": 90.0,
                        "target": [0.0, 0.0, 0.0], "targetOffset": [0.0, 0.0, 0.0],
                        "targetOrientation": [0.0, 0.0, 0.0, 1.0], "fovy": 45.0, "near": 0.5, "far": 5000.0},
        "followMode": "follow-pose", "followTf": LIDAR_FRAME,
        "scene": {"transforms": {"showLabel": False}},
        "transforms": {},
        "topics": topics,
        "layers": {"grid": {"layerId": "foxglove.Grid", "visible": True, "frameId": LIDAR_FRAME, "size": 100.0,
                            "divisions": 20}},
    }
    config["RawMessages!views"] = {"topicPath": f"{VIEWS_TOPIC}.views", "expansion": "all"}
    images = _split("column", _row([f"Image!{c}" for c in FRONT_ROW]), _row([f"Image!{c}" for c in BACK_ROW]), 50.0)
    bottom = _split("row", "3D!occupancy", "RawMessages!views", 78.0)
    return {"configById": config, "globalVariables": {}, "userNodes": {}, "playbackConfig": {"speed": 1.0},
            "layout": _split("column", images, bottom, 40.0)}


def render() -> str:
    return json.dumps(layout(), indent=2) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--check", action="store_true", help="exit 1 if layout.json differs from what this makes")
    args = p.parse_args(argv)
    if args.check:
        same = OUT.is_file() and OUT.read_text() == render()
        print(f"{OUT}: {'up to date' if same else 'differs: run python deploy/foxglove/layout.py'}")
        return 0 if same else 1
    OUT.write_text(render())
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
