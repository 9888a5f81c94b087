"""docs/design.md §11's stable path ``model.metrics`` (``OccupancyMetrics``, SurroundOcc's IoU and mIoU).

Nothing is defined here: the code is ``model.network.metrics``; this name stays because users and outside
checks import it. Code inside ``model/`` imports the room's path.
"""

from model.network.metrics import OccupancyMetrics

__all__ = ["OccupancyMetrics"]
