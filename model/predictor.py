"""The service's door into ``model`` (docs/design.md §2) and docs/design.md §11's stable path ``model.predictor.Predictor``.

The implementation is ``model.inference.predictor``; this module names its public API, so that the service and
users' code do not depend on how ``model/`` is laid out inside (the import contracts let ``service`` import
this module and ``model.errors`` only).
"""

from model.inference.predictor import (
    RIG_PROFILES,
    CameraInput,
    CameraSet,
    CheckpointError,
    InputError,
    Prediction,
    Predictor,
    ViewResult,
    default_checkpoint,
    verify_checkpoint,
    view_results,
)

__all__ = ["RIG_PROFILES", "CameraInput", "CameraSet", "CheckpointError", "InputError", "Prediction", "Predictor",
           "ViewResult", "default_checkpoint", "verify_checkpoint", "view_results"]
