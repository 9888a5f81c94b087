"""The network and its parts: ``config`` (sizes, classes, variants), ``backbone``, ``lifting`` (2D -> voxels),
``mmr`` (Multi-view Masked Reconstruction), ``fmm`` (Feature Memory Module), ``head``, ``m2occ`` (the assembled
``M2Occ``), ``rig`` (cameras and calibration), ``voxels``, ``losses`` and ``metrics``.

The bottom room: it imports ``m2occ.model.errors`` and nothing else of ``m2occ.model`` (contract), so a change to FMM or
MMR is read here alone.
"""


def __getattr__(name: str) -> object:
    # docs/architecture.md ("Stable Python and CLI surface")'s stable name ``m2occ.model.network.M2Occ``, resolved on first
    # use so that importing a torch-free part
    # (``m2occ.model.network.config``, the command line's choices) does not load torch.
    if name == "M2Occ":
        from m2occ.model.network.m2occ import M2Occ

        return M2Occ
    raise AttributeError(f"module 'm2occ.model.network' has no attribute {name!r}")
