"""Data: nuScenes-format datasets (``nuscenes``), the synthetic scene generator (``synth``, ``synth_scene``,
``synth_render``) and atomic file writes (``atomic``, used by every room that writes a file).

Imports ``m2occ.model.network`` (classes, rigs, voxel labels) and ``m2occ.model.errors`` only.
"""
