"""The service's door into ``m2occ.model`` (docs/architecture.md), the stable path
``m2occ.model.predictor.Predictor``.

The implementation is ``m2occ.model.inference.predictor``; this module names its public API, so that the service and
users' code do not depend on how ``model/`` is laid out inside (the import contracts let ``m2occ.service`` import
this module and ``m2occ.model.errors`` only).
"""

from m2occ.model.inference.predictor import (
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
