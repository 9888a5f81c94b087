"""docs/architecture.md ("Stable Python and CLI surface")'s stable path ``m2occ.model.rig`` (``Rig``, ``Camera`` and the
calibration checks).

Nothing is defined here: the code is ``m2occ.model.network.rig``; this name stays because users and outside checks
import it. Code inside ``model/`` imports the room's path.
"""

from m2occ.model.network.rig import Camera, Rig, check_intrinsics, check_pose, decompose_lidar2img

__all__ = ["Camera", "Rig", "check_intrinsics", "check_pose", "decompose_lidar2img"]
