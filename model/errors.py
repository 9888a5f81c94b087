"""Typed errors of the model package; each carries the offending field so callers can name it.

The service maps these to HTTP 4xx / gRPC status codes in one place (service code), never by
parsing messages.
"""

from __future__ import annotations

from m2occ.proto.errors import UsageError


class M2OccError(UsageError):
    """Base class: ``field`` names the offending input (a dotted path such as ``cameras[2].intrinsics``).

    A ``UsageError``: the ``m2occ`` command prints it as one line and exits 2.
    """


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
