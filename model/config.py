"""docs/architecture.md ("Stable Python and CLI surface")'s stable path ``m2occ.model.config`` (``get_config``,
``ModelConfig``, the classes and cameras).

Nothing is defined here: the configs are the network's (``m2occ.model.network.config``); this name stays because
users and outside checks import it. Code inside ``model/`` imports the room's path.
"""

from m2occ.model.network.config import *  # noqa: F403  (the module's own __all__ is the surface)
from m2occ.model.network.config import __all__  # noqa: F401
