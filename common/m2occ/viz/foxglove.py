"""One occupancy frame as Foxglove sees it: its messages, an MCAP recording of them, and reading one back.

The one place a frame becomes Foxglove messages (``frame_messages``); ``m2occ predict --mcap``, ``m2occ score
--mcap`` and the live viewer of ``m2occ serve --foxglove`` all use it, so a recording and a live view hold the
same topics. Messages are the Foxglove schemas (``foxglove-sdk``'s ``foxglove.messages``, protobuf-encoded), the
view statuses a JSON message; files are written with the ``mcap`` library (zstd chunks).

Topics (``FIXED_TOPICS`` + ``camera_topics(name)`` per camera; ``deploy/foxglove/layout.json`` names them):

* ``/m2occ/occupancy``: ``foxglove.VoxelGrid`` of the prediction in frame ``lidar``, its corner at the grid's
  ``pc_range`` minimum, cells of ``voxel_size``, in Foxglove's Z-Y-X order. Each cell holds the fields ``label``
  (the class index, uint8), ``red``, ``green``, ``blue``, ``alpha`` (the class colours of ``m2occ.proto.vocab``; empty
  and ignored voxels fully transparent) and, when the reply has it, ``confidence`` (uint8, 255 = certain).
  ``color_by="confidence"`` paints occupied voxels from red (unsure) to green (certain) instead of by class.
* ``/m2occ/ground_truth``: the same for the labels, where the frame has them (255 = not observed: transparent).
* ``/m2occ/views``: JSON ``m2occ.Views``: the frame's ids, the model, and every camera's status (present /
  reconstructed / missing), as the reply said it.
* ``/m2occ/labels``: ``foxglove.SceneUpdate``, one billboard text per camera ("CAM_BACK: reconstructed") two metres
  in front of it, coloured by status (the 3D panel's labels).
* ``/tf``: ``foxglove.FrameTransforms`` from ``lidar`` to each calibrated camera (its ``sensor2lidar`` pose).
* ``/<CAM>/image/compressed``: ``foxglove.CompressedImage``, the image bytes exactly as they were sent (present
  cameras only: a missing camera has no image, its status says so).
* ``/<CAM>/camera_info``: ``foxglove.CameraCalibration`` (K, P = [K | 0], no distortion: nuScenes images are
  rectified), for every camera with calibration; the 3D panel draws it as the camera's frustum.

Every message carries the frame's own timestamp (the request's ``timestamp_us``; the receive time where a
request has none), and is logged at that time, so a recording plays in the frames' own time order.

``Recording`` writes whole files only: into a temporary file beside the target, renamed over it by ``close``;
an error or a killed process leaves no file that looks complete (``TMP_MARK`` names the leftovers).
``read_recording`` decodes a file with the stock ``mcap`` reader (protobuf through ``mcap-protobuf-support``).
"""

from __future__ import annotations

import functools
import json
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from foxglove.messages import (
    CameraCalibration,
    Color,
    CompressedImage,
    FrameTransform,
    FrameTransforms,
    PackedElementField,
    PackedElementFieldNumericType,
    Pose,
    Quaternion,
    SceneEntity,
    SceneUpdate,
    TextPrimitive,
    Timestamp,
    Vector3,
    VoxelGrid,
)
from mcap.writer import CompressionType, Writer

from m2occ.proto.errors import UsageError
from m2occ.proto.vocab import CLASS_COLORS, MISSING, PRESENT, RECONSTRUCTED

__all__ = [
    "FIXED_TOPICS", "GRID_TOPIC", "GROUND_TRUTH_TOPIC", "LABELS_TOPIC", "LIDAR_FRAME", "TF_TOPIC", "TMP_MARK",
    "VIEWS_TOPIC", "CameraFrame", "ChannelSpec", "DecodedMessage", "Message", "OccupancyFrame", "Recording",
    "calibration_topic", "camera_topics", "channel_specs", "check_target", "frame_messages", "grid_arrays",
    "image_topic", "read_recording", "recorded_frames",
]

LIDAR_FRAME = "lidar"  # the grid's frame, as the wire's VoxelGrid.frame says
GRID_TOPIC = "/m2occ/occupancy"
GROUND_TRUTH_TOPIC = "/m2occ/ground_truth"
VIEWS_TOPIC = "/m2occ/views"
LABELS_TOPIC = "/m2occ/labels"
TF_TOPIC = "/tf"
FIXED_TOPICS = (GRID_TOPIC, GROUND_TRUTH_TOPIC, VIEWS_TOPIC, LABELS_TOPIC, TF_TOPIC)
TMP_MARK = ".partial-"  # "<name>.mcap.partial-<pid>": a recording being written (never a finished one)


def image_topic(camera: str) -> str:
    return f"/{camera}/image/compressed"


def calibration_topic(camera: str) -> str:
    return f"/{camera}/camera_info"


def camera_topics(camera: str) -> tuple[str, str]:
    return image_topic(camera), calibration_topic(camera)


@dataclass(frozen=True)
class CameraFrame:
    """One camera of a frame: its status, the image as sent (None = missing) and its calibration (None = none)."""

    name: str
    status: str  # m2occ.proto.vocab.VIEW_STATUSES
    image: bytes | None = None
    width: int = 0  # the size the calibration refers to
    height: int = 0
    intrinsics: np.ndarray | None = None  # [3, 3]
    sensor2lidar: np.ndarray | None = None  # [4, 4], camera -> LiDAR


@dataclass(frozen=True)
class OccupancyFrame:
    """What a reply says about one frame, with the request's images and calibration."""

    timestamp_ns: int
    labels: np.ndarray  # uint8 [X, Y, Z]
    pc_range: Sequence[float]  # [x_min, y_min, z_min, x_max, y_max, z_max] metres
    voxel_size: Sequence[float]  # [3] metres
    cameras: Sequence[CameraFrame]
    confidence: np.ndarray | None = None  # uint8 [X, Y, Z]
    ground_truth: np.ndarray | None = None  # uint8 [X, Y, Z], 255 = not observed
    frame_id: str = ""
    vehicle_id: str = ""
    request_id: str = ""
    model: str = ""


@dataclass(frozen=True)
class ChannelSpec:
    """A topic and how its messages are encoded (what an MCAP channel and a WebSocket advertisement carry)."""

    topic: str
    schema_name: str
    schema_encoding: str  # "protobuf" (schema_data = a FileDescriptorSet) | "jsonschema"
    schema_data: bytes
    message_encoding: str  # "protobuf" | "json"


@dataclass(frozen=True)
class Message:
    channel: ChannelSpec
    log_time_ns: int
    data: bytes


_VIEWS_SCHEMA = json.dumps({
    "title": "m2occ.Views", "type": "object",
    "properties": {
        "timestamp": {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
        "frame_id": {"type": "string"}, "vehicle_id": {"type": "string"}, "request_id": {"type": "string"},
        "model": {"type": "string"},
        "views": {"type": "array", "items": {"type": "object", "properties": {
            "name": {"type": "string"}, "status": {"type": "string", "enum": [PRESENT, RECONSTRUCTED, MISSING]}}}},
    },
}).encode()


def _proto_spec(topic: str, cls: type) -> ChannelSpec:
    s = cls.get_schema()
    return ChannelSpec(topic, s.name, s.encoding, bytes(s.data), "protobuf")


def channel_specs(cameras: Sequence[str]) -> dict[str, ChannelSpec]:
    """Every topic a frame of a rig with these cameras may have, by topic (built once per rig: do not change it)."""
    return _channel_specs(tuple(cameras))


@functools.cache
def _channel_specs(cameras: tuple[str, ...]) -> dict[str, ChannelSpec]:
    specs = [_proto_spec(GRID_TOPIC, VoxelGrid), _proto_spec(GROUND_TRUTH_TOPIC, VoxelGrid),
             ChannelSpec(VIEWS_TOPIC, "m2occ.Views", "jsonschema", _VIEWS_SCHEMA, "json"),
             _proto_spec(LABELS_TOPIC, SceneUpdate), _proto_spec(TF_TOPIC, FrameTransforms)]
    for cam in cameras:
        specs += [_proto_spec(image_topic(cam), CompressedImage), _proto_spec(calibration_topic(cam), CameraCalibration)]
    return {s.topic: s for s in specs}


# ---- frame -> messages ------------------------------------------------------------------------------
_U8 = PackedElementFieldNumericType.Uint8
_RGBA = np.zeros((256, 4), dtype=np.uint8)  # label -> RGBA; 0 (empty), 255 (ignored) and unknown stay transparent
_RGBA[1:len(CLASS_COLORS), :3] = CLASS_COLORS[1:]
_RGBA[1:len(CLASS_COLORS), 3] = 255
_RGBA32 = _RGBA.view(np.uint32).reshape(256)
# confidence -> RGB, red (0) through yellow to green (255)
_RAMP = np.stack([np.clip(510 - 2 * np.arange(256), 0, 255), np.clip(2 * np.arange(256), 0, 255),
                  np.zeros(256)], 1).astype(np.uint8)
_STATUS_COLOUR = {PRESENT: Color(r=0.2, g=0.8, b=0.2, a=1.0), RECONSTRUCTED: Color(r=1.0, g=0.65, b=0.0, a=1.0),
                  MISSING: Color(r=0.9, g=0.1, b=0.1, a=1.0)}


def _stamp(ns: int) -> Timestamp:
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def grid_message(labels: np.ndarray, pc_range: Sequence[float], voxel_size: Sequence[float], timestamp_ns: int,
                 confidence: np.ndarray | None = None, color_by: str = "class") -> VoxelGrid:
    """labels uint8 [X, Y, Z] (and confidence, the same shape) -> a VoxelGrid in the LiDAR frame."""
    if labels.ndim != 3 or labels.dtype != np.uint8:
        raise ValueError(f"labels must be uint8 [X, Y, Z], got {labels.dtype} {labels.shape}")
    if confidence is not None and confidence.shape != labels.shape:
        raise ValueError(f"confidence {confidence.shape} differs from labels {labels.shape}")
    if color_by not in ("class", "confidence"):
        raise ValueError(f"color_by must be 'class' or 'confidence', got {color_by!r}")
    if color_by == "confidence" and confidence is None:
        raise ValueError("color_by='confidence' needs the confidence grid")
    x, y, z = labels.shape
    zyx = np.ascontiguousarray(labels.transpose(2, 1, 0))  # Foxglove's order: z slowest, then y, then x
    names = ["label", "red", "green", "blue", "alpha"] + (["confidence"] if confidence is not None else [])
    cells = np.empty((z, y, x, len(names)), dtype=np.uint8)
    cells[..., 0] = zyx
    cells[..., 1:5] = _RGBA32[zyx].view(np.uint8).reshape(z, y, x, 4)  # one 32-bit gather per voxel
    if confidence is not None:
        czyx = confidence.transpose(2, 1, 0)
        cells[..., 5] = czyx
        if color_by == "confidence":
            cells[..., 1:4] = np.where(cells[..., 4:5] > 0, _RAMP[czyx], 0)
    stride = len(names)
    return VoxelGrid(
        timestamp=_stamp(timestamp_ns), frame_id=LIDAR_FRAME,
        pose=Pose(position=Vector3(x=float(pc_range[0]), y=float(pc_range[1]), z=float(pc_range[2])),
                  orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)),
        row_count=y, column_count=x,
        cell_size=Vector3(x=float(voxel_size[0]), y=float(voxel_size[1]), z=float(voxel_size[2])),
        slice_stride=x * y * stride, row_stride=x * stride, cell_stride=stride,
        fields=[PackedElementField(name=n, offset=i, type=_U8) for i, n in enumerate(names)],
        data=cells.tobytes())


def _quaternion(rot: np.ndarray) -> Quaternion:
    """A rotation matrix [3, 3] as a unit quaternion (the largest of w, x, y, z computed first: stable)."""
    m = rot
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    n = float(np.sqrt(w * w + x * x + y * y + z * z))
    return Quaternion(x=float(x) / n, y=float(y) / n, z=float(z) / n, w=float(w) / n)


def _image_format(data: bytes) -> str:
    return "png" if data[:8] == b"\x89PNG\r\n\x1a\n" else "jpeg"


def _calibrated(c: CameraFrame) -> bool:
    return c.intrinsics is not None and c.sensor2lidar is not None


def _label(c: CameraFrame, stamp: Timestamp) -> SceneEntity:
    # two metres in front of the camera, half a metre above it
    pos = c.sensor2lidar[:3, 3] + c.sensor2lidar[:3, :3] @ np.array([0.0, 0.0, 2.0]) + np.array([0.0, 0.0, 0.5])
    text = TextPrimitive(pose=Pose(position=Vector3(x=float(pos[0]), y=float(pos[1]), z=float(pos[2])),
                                   orientation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)),
                         billboard=True, font_size=14.0, scale_invariant=True,
                         color=_STATUS_COLOUR.get(c.status, _STATUS_COLOUR[MISSING]), text=f"{c.name}: {c.status}")
    return SceneEntity(timestamp=stamp, frame_id=LIDAR_FRAME, id=c.name, texts=[text])


def frame_messages(frame: OccupancyFrame, color_by: str = "class") -> list[Message]:
    """Every message of one frame, each on its topic's channel (``channel_specs`` of its cameras)."""
    specs = channel_specs([c.name for c in frame.cameras])
    ts = frame.timestamp_ns
    stamp = _stamp(ts)
    out: list[Message] = []

    def add(topic: str, data: bytes) -> None:
        out.append(Message(specs[topic], ts, data))

    add(GRID_TOPIC, grid_message(frame.labels, frame.pc_range, frame.voxel_size, ts, frame.confidence,
                                 color_by).encode())
    if frame.ground_truth is not None:
        add(GROUND_TRUTH_TOPIC, grid_message(frame.ground_truth, frame.pc_range, frame.voxel_size, ts).encode())
    add(VIEWS_TOPIC, json.dumps({
        "timestamp": {"sec": stamp.sec, "nsec": stamp.nsec}, "frame_id": frame.frame_id,
        "vehicle_id": frame.vehicle_id, "request_id": frame.request_id, "model": frame.model,
        "views": [{"name": c.name, "status": c.status} for c in frame.cameras]}).encode())
    calibrated = [c for c in frame.cameras if _calibrated(c)]
    if calibrated:
        add(LABELS_TOPIC, SceneUpdate(entities=[_label(c, stamp) for c in calibrated]).encode())
        add(TF_TOPIC, FrameTransforms(transforms=[FrameTransform(
            timestamp=stamp, parent_frame_id=LIDAR_FRAME, child_frame_id=c.name,
            translation=Vector3(x=float(c.sensor2lidar[0, 3]), y=float(c.sensor2lidar[1, 3]),
                                z=float(c.sensor2lidar[2, 3])),
            rotation=_quaternion(c.sensor2lidar[:3, :3])) for c in calibrated]).encode())
    for c in frame.cameras:
        if c.image is not None:
            add(image_topic(c.name), CompressedImage(timestamp=stamp, frame_id=c.name, data=c.image,
                                                     format=_image_format(c.image)).encode())
        if _calibrated(c):
            k = np.asarray(c.intrinsics, dtype=np.float64)
            p = np.concatenate([k, np.zeros((3, 1))], 1)
            add(calibration_topic(c.name), CameraCalibration(
                timestamp=stamp, frame_id=c.name, width=int(c.width), height=int(c.height),
                distortion_model="plumb_bob", D=[0.0] * 5, K=k.reshape(-1).tolist(),
                R=np.eye(3).reshape(-1).tolist(), P=p.reshape(-1).tolist()).encode())
    return out


# ---- recordings ---------------------------------------------------------------------------------------
def check_target(path: str | Path, field: str) -> Path:
    """``path`` as a recording's target, or a ``UsageError`` on ``field`` saying why it cannot be one."""
    p = Path(path)
    if p.is_dir():
        raise UsageError(field, f"{p}: is a folder (give the .mcap file to write)")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise UsageError(field, f"{p}: no folder {parent}")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UsageError(field, f"{p}: cannot write in {parent}")
    return p


class Recording:
    """An MCAP file written whole: messages go into ``<path>.partial-<pid>``, renamed over ``path`` by ``close``.

    ``abort`` (and leaving a ``with`` block by an exception) deletes the partial file. ``metadata`` is written
    as the MCAP metadata record ``m2occ``.
    """

    def __init__(self, path: str | Path, field: str = "mcap", metadata: dict[str, str] | None = None) -> None:
        self.path = check_target(path, field)
        self.tmp = self.path.with_name(f"{self.path.name}{TMP_MARK}{os.getpid()}")
        try:
            self._file = open(self.tmp, "wb")  # noqa: SIM115 - closed by close() / abort()
        except OSError as exc:
            raise UsageError(field, f"{self.path}: cannot write ({exc.strerror})") from exc
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile="", library="m2occ")
        if metadata:
            self._writer.add_metadata("m2occ", metadata)
        self._schemas: dict[tuple[str, str], int] = {}
        self._channels: dict[str, int] = {}
        self.frames = 0

    def _channel(self, spec: ChannelSpec) -> int:
        if spec.topic not in self._channels:
            key = (spec.schema_name, spec.schema_encoding)
            if key not in self._schemas:
                self._schemas[key] = self._writer.register_schema(spec.schema_name, spec.schema_encoding,
                                                                  spec.schema_data)
            self._channels[spec.topic] = self._writer.register_channel(spec.topic, spec.message_encoding,
                                                                       self._schemas[key])
        return self._channels[spec.topic]

    def write(self, frame: OccupancyFrame, color_by: str = "class") -> None:
        self.write_messages(frame_messages(frame, color_by=color_by))
        self.frames += 1

    def write_messages(self, messages: Sequence[Message]) -> None:
        for m in messages:
            self._writer.add_message(self._channel(m.channel), log_time=m.log_time_ns, data=m.data,
                                     publish_time=m.log_time_ns)

    def close(self) -> Path:
        """Finish the file, flush it to disk and put it in place; returns its path."""
        self._writer.finish()
        self._file.flush()
        os.fsync(self._file.fileno())
        self._file.close()
        os.replace(self.tmp, self.path)
        return self.path

    def abort(self) -> None:
        self._file.close()
        self.tmp.unlink(missing_ok=True)

    def __enter__(self) -> Recording:
        return self

    def __exit__(self, exc_type: object, *_: object) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()


# ---- reading ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class DecodedMessage:
    topic: str
    schema_name: str
    log_time_ns: int
    message: object  # a protobuf message (Foxglove schemas) or a dict (JSON)


def _json_decoders() -> object:
    from mcap.decoder import DecoderFactory

    class JsonDecoders(DecoderFactory):
        def decoder_for(self, message_encoding: str, schema: object):
            return (lambda data: json.loads(data)) if message_encoding == "json" else None

    return JsonDecoders()


def read_recording(path: str | Path) -> Iterator[DecodedMessage]:
    """Every message of an MCAP file in log-time order, decoded by the stock reader."""
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory(), _json_decoders()])
        for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=True):
            yield DecodedMessage(channel.topic, schema.name if schema else "", message.log_time, decoded)


def grid_arrays(grid: object) -> dict[str, np.ndarray]:
    """A decoded ``foxglove.VoxelGrid`` of uint8 fields -> each field as uint8 [X, Y, Z]."""
    x, y, stride = grid.column_count, grid.row_count, grid.cell_stride
    cells = np.frombuffer(grid.data, dtype=np.uint8).reshape(-1, y, x, stride)  # [Z, Y, X, fields]
    return {f.name: np.ascontiguousarray(cells[..., f.offset].transpose(2, 1, 0)) for f in grid.fields}


def recorded_frames(path: str | Path) -> list[dict]:
    """A recording's frames in time order, each ``{"timestamp_ns", "labels", "ground_truth" (or None), "views"
    (camera -> status), "images" (camera -> the bytes as sent)}``: what a picture of a recording draws from."""
    frames: dict[int, dict] = {}
    for m in read_recording(path):
        f = frames.setdefault(m.log_time_ns, {"timestamp_ns": m.log_time_ns, "labels": None, "ground_truth": None,
                                              "views": {}, "images": {}})
        if m.topic == GRID_TOPIC:
            f["labels"] = grid_arrays(m.message)["label"]
        elif m.topic == GROUND_TRUTH_TOPIC:
            f["ground_truth"] = grid_arrays(m.message)["label"]
        elif m.topic == VIEWS_TOPIC:
            f["views"] = {v["name"]: v["status"] for v in m.message["views"]}
        elif m.schema_name == "foxglove.CompressedImage":
            f["images"][m.message.frame_id] = bytes(m.message.data)
    return [frames[t] for t in sorted(frames) if frames[t]["labels"] is not None]
