"""Typed errors of the model package; each carries the offending field so callers can name it.

The service maps these to HTTP 4xx / gRPC status codes in one place (service code), never by
parsing messages.
"""

from __future__ import annotations


class M2OccError(Exception):
    """Base class: ``field`` names the offending input (a dotted path such as ``cameras[2].intrinsics``)."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message


class ConfigError(M2OccError):
    """A model config field is invalid or does not match a checkpoint."""


class CalibrationError(M2OccError):
    """Camera calibration is unusable: wrong shape, NaN/Inf, singular intrinsics, not a rotation, N < 2."""


class InputError(M2OccError):
    """An inference input (image, mask, camera name) is invalid."""


class CheckpointError(M2OccError):
    """A checkpoint is missing, corrupted (sha256 mismatch) or does not match the requested config."""


class DataError(M2OccError):
    """A dataset file is missing or malformed."""
