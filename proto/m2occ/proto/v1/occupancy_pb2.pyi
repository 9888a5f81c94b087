from google.protobuf.internal import containers as _containers
from google.protobuf.internal import enum_type_wrapper as _enum_type_wrapper
from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from collections.abc import Iterable as _Iterable, Mapping as _Mapping
from typing import ClassVar as _ClassVar, Optional as _Optional, Union as _Union

DESCRIPTOR: _descriptor.FileDescriptor

class Encoding(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    ENCODING_UNSPECIFIED: _ClassVar[Encoding]
    ZSTD: _ClassVar[Encoding]
    LZ4: _ClassVar[Encoding]
    RLE: _ClassVar[Encoding]
    SPARSE: _ClassVar[Encoding]
    RAW: _ClassVar[Encoding]

class ViewStatus(int, metaclass=_enum_type_wrapper.EnumTypeWrapper):
    __slots__ = ()
    VIEW_STATUS_UNSPECIFIED: _ClassVar[ViewStatus]
    PRESENT: _ClassVar[ViewStatus]
    MISSING: _ClassVar[ViewStatus]
    RECONSTRUCTED: _ClassVar[ViewStatus]
ENCODING_UNSPECIFIED: Encoding
ZSTD: Encoding
LZ4: Encoding
RLE: Encoding
SPARSE: Encoding
RAW: Encoding
VIEW_STATUS_UNSPECIFIED: ViewStatus
PRESENT: ViewStatus
MISSING: ViewStatus
RECONSTRUCTED: ViewStatus

class Camera(_message.Message):
    __slots__ = ("name", "image", "width", "height", "intrinsics", "sensor2lidar", "lidar2img")
    NAME_FIELD_NUMBER: _ClassVar[int]
    IMAGE_FIELD_NUMBER: _ClassVar[int]
    WIDTH_FIELD_NUMBER: _ClassVar[int]
    HEIGHT_FIELD_NUMBER: _ClassVar[int]
    INTRINSICS_FIELD_NUMBER: _ClassVar[int]
    SENSOR2LIDAR_FIELD_NUMBER: _ClassVar[int]
    LIDAR2IMG_FIELD_NUMBER: _ClassVar[int]
    name: str
    image: bytes
    width: int
    height: int
    intrinsics: _containers.RepeatedScalarFieldContainer[float]
    sensor2lidar: _containers.RepeatedScalarFieldContainer[float]
    lidar2img: _containers.RepeatedScalarFieldContainer[float]
    def __init__(self, name: _Optional[str] = ..., image: _Optional[bytes] = ..., width: _Optional[int] = ..., height: _Optional[int] = ..., intrinsics: _Optional[_Iterable[float]] = ..., sensor2lidar: _Optional[_Iterable[float]] = ..., lidar2img: _Optional[_Iterable[float]] = ...) -> None: ...

class PredictRequest(_message.Message):
    __slots__ = ("vehicle_id", "frame_id", "timestamp_us", "rig", "encoding", "return_confidence", "cameras", "request_id")
    VEHICLE_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_ID_FIELD_NUMBER: _ClassVar[int]
    TIMESTAMP_US_FIELD_NUMBER: _ClassVar[int]
    RIG_FIELD_NUMBER: _ClassVar[int]
    ENCODING_FIELD_NUMBER: _ClassVar[int]
    RETURN_CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    CAMERAS_FIELD_NUMBER: _ClassVar[int]
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    vehicle_id: str
    frame_id: str
    timestamp_us: int
    rig: str
    encoding: Encoding
    return_confidence: bool
    cameras: _containers.RepeatedCompositeFieldContainer[Camera]
    request_id: str
    def __init__(self, vehicle_id: _Optional[str] = ..., frame_id: _Optional[str] = ..., timestamp_us: _Optional[int] = ..., rig: _Optional[str] = ..., encoding: _Optional[_Union[Encoding, str]] = ..., return_confidence: _Optional[bool] = ..., cameras: _Optional[_Iterable[_Union[Camera, _Mapping]]] = ..., request_id: _Optional[str] = ...) -> None: ...

class VoxelGrid(_message.Message):
    __slots__ = ("shape", "dtype", "order", "encoding", "data", "pc_range", "voxel_size", "frame")
    SHAPE_FIELD_NUMBER: _ClassVar[int]
    DTYPE_FIELD_NUMBER: _ClassVar[int]
    ORDER_FIELD_NUMBER: _ClassVar[int]
    ENCODING_FIELD_NUMBER: _ClassVar[int]
    DATA_FIELD_NUMBER: _ClassVar[int]
    PC_RANGE_FIELD_NUMBER: _ClassVar[int]
    VOXEL_SIZE_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    shape: _containers.RepeatedScalarFieldContainer[int]
    dtype: str
    order: str
    encoding: Encoding
    data: bytes
    pc_range: _containers.RepeatedScalarFieldContainer[float]
    voxel_size: _containers.RepeatedScalarFieldContainer[float]
    frame: str
    def __init__(self, shape: _Optional[_Iterable[int]] = ..., dtype: _Optional[str] = ..., order: _Optional[str] = ..., encoding: _Optional[_Union[Encoding, str]] = ..., data: _Optional[bytes] = ..., pc_range: _Optional[_Iterable[float]] = ..., voxel_size: _Optional[_Iterable[float]] = ..., frame: _Optional[str] = ...) -> None: ...

class View(_message.Message):
    __slots__ = ("name", "status", "left_evidence", "right_evidence")
    NAME_FIELD_NUMBER: _ClassVar[int]
    STATUS_FIELD_NUMBER: _ClassVar[int]
    LEFT_EVIDENCE_FIELD_NUMBER: _ClassVar[int]
    RIGHT_EVIDENCE_FIELD_NUMBER: _ClassVar[int]
    name: str
    status: ViewStatus
    left_evidence: bool
    right_evidence: bool
    def __init__(self, name: _Optional[str] = ..., status: _Optional[_Union[ViewStatus, str]] = ..., left_evidence: _Optional[bool] = ..., right_evidence: _Optional[bool] = ...) -> None: ...

class ModelInfo(_message.Message):
    __slots__ = ("name", "sha256", "variant", "config", "classes", "camera_names", "image_size", "grid_shape", "pc_range", "voxel_size", "frame", "runtime", "precision")
    NAME_FIELD_NUMBER: _ClassVar[int]
    SHA256_FIELD_NUMBER: _ClassVar[int]
    VARIANT_FIELD_NUMBER: _ClassVar[int]
    CONFIG_FIELD_NUMBER: _ClassVar[int]
    CLASSES_FIELD_NUMBER: _ClassVar[int]
    CAMERA_NAMES_FIELD_NUMBER: _ClassVar[int]
    IMAGE_SIZE_FIELD_NUMBER: _ClassVar[int]
    GRID_SHAPE_FIELD_NUMBER: _ClassVar[int]
    PC_RANGE_FIELD_NUMBER: _ClassVar[int]
    VOXEL_SIZE_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    RUNTIME_FIELD_NUMBER: _ClassVar[int]
    PRECISION_FIELD_NUMBER: _ClassVar[int]
    name: str
    sha256: str
    variant: str
    config: str
    classes: _containers.RepeatedScalarFieldContainer[str]
    camera_names: _containers.RepeatedScalarFieldContainer[str]
    image_size: _containers.RepeatedScalarFieldContainer[int]
    grid_shape: _containers.RepeatedScalarFieldContainer[int]
    pc_range: _containers.RepeatedScalarFieldContainer[float]
    voxel_size: _containers.RepeatedScalarFieldContainer[float]
    frame: str
    runtime: str
    precision: str
    def __init__(self, name: _Optional[str] = ..., sha256: _Optional[str] = ..., variant: _Optional[str] = ..., config: _Optional[str] = ..., classes: _Optional[_Iterable[str]] = ..., camera_names: _Optional[_Iterable[str]] = ..., image_size: _Optional[_Iterable[int]] = ..., grid_shape: _Optional[_Iterable[int]] = ..., pc_range: _Optional[_Iterable[float]] = ..., voxel_size: _Optional[_Iterable[float]] = ..., frame: _Optional[str] = ..., runtime: _Optional[str] = ..., precision: _Optional[str] = ...) -> None: ...

class PredictResponse(_message.Message):
    __slots__ = ("grid", "confidence", "classes", "views", "model", "timing_ms", "request_id", "vehicle_id", "frame_id", "timestamp_us")
    class TimingMsEntry(_message.Message):
        __slots__ = ("key", "value")
        KEY_FIELD_NUMBER: _ClassVar[int]
        VALUE_FIELD_NUMBER: _ClassVar[int]
        key: str
        value: float
        def __init__(self, key: _Optional[str] = ..., value: _Optional[float] = ...) -> None: ...
    GRID_FIELD_NUMBER: _ClassVar[int]
    CONFIDENCE_FIELD_NUMBER: _ClassVar[int]
    CLASSES_FIELD_NUMBER: _ClassVar[int]
    VIEWS_FIELD_NUMBER: _ClassVar[int]
    MODEL_FIELD_NUMBER: _ClassVar[int]
    TIMING_MS_FIELD_NUMBER: _ClassVar[int]
    REQUEST_ID_FIELD_NUMBER: _ClassVar[int]
    VEHICLE_ID_FIELD_NUMBER: _ClassVar[int]
    FRAME_ID_FIELD_NUMBER: _ClassVar[int]
    TIMESTAMP_US_FIELD_NUMBER: _ClassVar[int]
    grid: VoxelGrid
    confidence: VoxelGrid
    classes: _containers.RepeatedScalarFieldContainer[str]
    views: _containers.RepeatedCompositeFieldContainer[View]
    model: ModelInfo
    timing_ms: _containers.ScalarMap[str, float]
    request_id: str
    vehicle_id: str
    frame_id: str
    timestamp_us: int
    def __init__(self, grid: _Optional[_Union[VoxelGrid, _Mapping]] = ..., confidence: _Optional[_Union[VoxelGrid, _Mapping]] = ..., classes: _Optional[_Iterable[str]] = ..., views: _Optional[_Iterable[_Union[View, _Mapping]]] = ..., model: _Optional[_Union[ModelInfo, _Mapping]] = ..., timing_ms: _Optional[_Mapping[str, float]] = ..., request_id: _Optional[str] = ..., vehicle_id: _Optional[str] = ..., frame_id: _Optional[str] = ..., timestamp_us: _Optional[int] = ...) -> None: ...

class GetModelInfoRequest(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...
