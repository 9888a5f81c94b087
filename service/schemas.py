"""The REST JSON schemas (pydantic models, nothing else): our API's request/response and errors, and the OIP's.

JSON body (``POST /v1/occupancy``)::

    {"vehicle_id": "veh-1", "frame_id": "f-0", "timestamp_us": 0, "rig": "nuscenes", "encoding": "zstd",
     "return_confidence": false, "request_id": "",
     "cameras": [{"name": "CAM_FRONT", "image": "<base64 JPEG/PNG>" | null, "width": 1600, "height": 900,
                  "intrinsics": [[fx,0,cx],[0,fy,cy],[0,0,1]], "sensor2lidar": [[...4x4...]],
                  "lidar2img": [[...4x4...]]}]}

A camera with no image, or a rig camera not listed, is missing. multipart/form-data: a JSON part
named ``request`` (same fields, images omitted) plus one file part per camera, named by the camera.
``application/x-protobuf``: ``m2occ.v1.PredictRequest``. Parsing lives in ``m2occ.service.wire``.

The reply's grid is in the LiDAR frame of the request's calibration (nuScenes: x right, y forward,
z up), C order x, y, z. These models also feed the OpenAPI document, so every ``$ref`` it holds is
one of them.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from m2occ.proto.vocab import DEFAULT_ENCODING, ENCODINGS, VIEW_STATUSES

FRAME_NOTE = (
    "The grid is in the LiDAR frame of the request's calibration (for nuScenes: x right, y forward, z up; "
    "CAM_FRONT looks along +y, yaw ~ +90 deg), C order over x, y, z ('xyz')."
)


class CameraJSON(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(description="camera name of the model's rig, e.g. CAM_BACK")
    image: str | None = Field(default=None, description="base64 JPEG or PNG; null or absent = missing view")
    width: int | None = Field(default=None, ge=1, le=65535, description="image size the calibration refers to")
    height: int | None = Field(default=None, ge=1, le=65535)
    intrinsics: list[list[float]] | None = Field(default=None, description="3x3")
    sensor2lidar: list[list[float]] | None = Field(default=None, description="4x4 camera -> LiDAR")
    lidar2img: list[list[float]] | None = Field(default=None, description="4x4 LiDAR -> pixels (alternative)")


class PredictRequestJSON(BaseModel):
    model_config = ConfigDict(extra="forbid")
    vehicle_id: str = Field(default="", max_length=128, description="letters, digits, '_', '-', '.'")
    frame_id: str = Field(default="", max_length=256)
    timestamp_us: int = 0
    rig: str | None = Field(default=None, description="rig profile giving calibration to cameras that send none")
    encoding: Literal[ENCODINGS] = Field(default=DEFAULT_ENCODING, description="grid encoding")
    return_confidence: bool = False
    request_id: str = Field(default="", max_length=128)
    cameras: list[CameraJSON] = Field(max_length=64)


class GridJSON(BaseModel):
    shape: list[int]
    dtype: str = "uint8"
    order: str = "xyz"
    encoding: str
    data: str = Field(description="base64 of the encoded grid")
    pc_range: list[float]
    voxel_size: list[float]
    frame: str = Field(default="lidar", description=FRAME_NOTE)


class ViewJSON(BaseModel):
    name: str
    status: Literal[VIEW_STATUSES] = Field(description="present | missing (not used by the network) | reconstructed "
                                           "(features recovered by MMR)")
    left_evidence: bool = False
    right_evidence: bool = False


class ModelJSON(BaseModel):
    name: str
    sha256: str
    variant: str = ""
    config: str = ""


class PredictResponseJSON(BaseModel):
    grid: GridJSON
    confidence: GridJSON | None = None
    classes: list[str]
    views: list[ViewJSON]
    model: ModelJSON
    timing_ms: dict[str, float]
    request_id: str
    vehicle_id: str = ""
    frame_id: str = ""
    timestamp_us: int = 0


class ErrorDetailJSON(BaseModel):
    code: str = Field(description="machine-readable reason, e.g. invalid_argument, overloaded")
    field: str = Field(description="the offending input as a dotted path (cameras[2].intrinsics), or ''")
    message: str


class ErrorJSON(BaseModel):
    """The error body of every /v1 route (and of the probes)."""

    error: ErrorDetailJSON
    request_id: str = ""


class ModelInfoJSON(BaseModel):
    name: str
    sha256: str
    variant: str
    config: str
    classes: list[str]
    camera_names: list[str]
    image_size: list[int] = Field(description="network input [H, W]")
    grid_shape: list[int]
    pc_range: list[float]
    voxel_size: list[float]
    frame: str
    runtime: str = Field("eager", description="where the forward pass runs: eager | compile | openvino | onnxruntime")
    precision: str = Field("fp32", description="fp32 | bf16 | int8")
    runtime_choice: dict[str, Any] | None = Field(
        None, description="how the runtime was chosen: asked (runtime/precision), how (asked | measured | cached | "
        "only candidate) and, when measured, the warm-up time of each candidate (ms)")
    specialised: bool = Field(True, description="whether the final graphs serve: OpenVINO compiles a static graph "
                              "per number of views in the background after start-up (until then its dynamic graphs "
                              "serve, 10-18 % slower); true for every other runtime")


class HealthJSON(BaseModel):
    model_config = ConfigDict(extra="allow")
    status: str | None = None
    ready: bool
    level: str = Field(description="OK | WARN | ERROR | STALE (as ROS diagnostics)")
    instance: str
    model: str
    sha256: str
    uptime_s: float
    requests: int
    errors: int
    queue_depth: int
    latency_p50_ms: float | None = None
    latency_p99_ms: float | None = None


# ---- Open Inference Protocol v2 (REST) ------------------------------------------------------------------
class OIPError(BaseModel):
    """The error body of every /v2 route, as the Open Inference Protocol specifies."""

    error: str


class OIPLive(BaseModel):
    live: bool


class OIPReady(BaseModel):
    ready: bool


class OIPServerMetadata(BaseModel):
    name: str
    version: str
    extensions: list[str]


class OIPTensorMetadata(BaseModel):
    name: str
    datatype: str
    shape: list[int]


class OIPModelMetadata(BaseModel):
    name: str
    versions: list[str]
    platform: str
    inputs: list[OIPTensorMetadata]
    outputs: list[OIPTensorMetadata]


Parameters = dict[str, bool | int | float | str]


class OIPRequestInput(BaseModel):
    name: str
    shape: list[int]
    datatype: str
    parameters: Parameters | None = None
    data: list | None = Field(default=None, description="row-major values (nested or flat); absent with binary_data_size")


class OIPRequestOutput(BaseModel):
    name: str
    parameters: Parameters | None = None


class OIPInferRequest(BaseModel):
    id: str | None = None
    parameters: Parameters | None = None
    inputs: list[OIPRequestInput]
    outputs: list[OIPRequestOutput] | None = None


class OIPResponseOutput(BaseModel):
    name: str
    shape: list[int]
    datatype: str
    parameters: Parameters | None = None
    data: list | None = None


class OIPInferResponse(BaseModel):
    model_name: str
    model_version: str | None = None
    id: str | None = None
    parameters: Parameters | None = None
    outputs: list[OIPResponseOutput]
