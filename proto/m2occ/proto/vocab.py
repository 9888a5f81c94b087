"""The wire vocabulary, written once: encodings, view statuses, camera and class names, the OIP model name.

Every part that speaks the wire (service, SDK, fleet monitor, batch scoring, the model's config)
takes these names from here; ``m2occ.proto.keys`` holds the Zenoh key builders, ``m2occ.proto.codec`` the
encodings' implementation.
"""

from __future__ import annotations

from m2occ.proto.codec import ENCODINGS
from m2occ.proto.v1 import occupancy_pb2 as pb

__all__ = [
    "CLASS_COLORS", "CLASS_NAMES", "DEFAULT_ENCODING", "ENCODINGS", "ENCODING_FROM_PB", "ENCODING_TO_PB", "LEVELS",
    "MISSING", "NUSCENES_CAMERAS", "OIP_MODEL", "PRESENT", "RECONSTRUCTED", "STATUS_FROM_PB", "STATUS_TO_PB",
    "VIEW_STATUSES",
]

DEFAULT_ENCODING = "zstd"
ENCODING_TO_PB = {"zstd": pb.ZSTD, "lz4": pb.LZ4, "rle": pb.RLE, "sparse": pb.SPARSE, "raw": pb.RAW}
ENCODING_FROM_PB = {v: k for k, v in ENCODING_TO_PB.items()} | {pb.ENCODING_UNSPECIFIED: DEFAULT_ENCODING}
assert set(ENCODING_TO_PB) == set(ENCODINGS), "codec and proto disagree on the encodings"

PRESENT, MISSING, RECONSTRUCTED = "present", "missing", "reconstructed"
VIEW_STATUSES = (PRESENT, MISSING, RECONSTRUCTED)
STATUS_TO_PB = {PRESENT: pb.PRESENT, MISSING: pb.MISSING, RECONSTRUCTED: pb.RECONSTRUCTED}
STATUS_FROM_PB = {v: k for k, v in STATUS_TO_PB.items()}

# The nuScenes rig in its camera order (the order of the network's camera axis for nuScenes models).
NUSCENES_CAMERAS: tuple[str, ...] = (
    "CAM_FRONT", "CAM_FRONT_RIGHT", "CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_LEFT", "CAM_BACK_RIGHT",
)

# SurroundOcc's 17 labels (0 = empty); a reply's ``classes`` lists them in this order.
CLASS_NAMES: tuple[str, ...] = (
    "empty", "barrier", "bicycle", "bus", "car", "construction_vehicle", "motorcycle", "pedestrian",
    "traffic_cone", "trailer", "truck", "driveable_surface", "other_flat", "sidewalk", "terrain", "manmade",
    "vegetation",
)
# The paper's figure colours (docs/architecture.md ("Class colours")); index = label, "empty" is never drawn.
CLASS_COLORS: tuple[tuple[int, int, int], ...] = (
    (0, 0, 0), (255, 120, 50), (255, 192, 203), (255, 255, 0), (0, 150, 245), (0, 255, 255), (200, 180, 0),
    (255, 0, 0), (255, 240, 150), (135, 60, 0), (160, 32, 240), (255, 0, 255), (139, 137, 137), (75, 0, 75),
    (150, 240, 80), (230, 230, 250), (0, 175, 0),
)

# Health and alert levels, as ROS diagnostics name them (diagnostic_msgs/DiagnosticStatus OK/WARN/ERROR/STALE).
LEVELS: tuple[str, ...] = ("OK", "WARN", "ERROR", "STALE")

# The model name on the Open Inference Protocol (``/v2/models/m2occ``, ``ModelInfer(model_name="m2occ")``).
OIP_MODEL = "m2occ"
