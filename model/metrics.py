"""docs/architecture.md ("Stable Python and CLI surface")'s stable path ``m2occ.model.metrics`` (``OccupancyMetrics``,
SurroundOcc's IoU and mIoU).

Nothing is defined here: the code is ``m2occ.model.network.metrics``; this name stays because users and outside
checks import it. Code inside ``model/`` imports the room's path.
"""

from m2occ.model.network.metrics import OccupancyMetrics

__all__ = ["OccupancyMetrics"]
