"""M²-Occ: the network, its data, training, evaluation and inference (no service code).

Rooms, lowest first; each may import the ones below it and ``m2occ.model.errors``, never one above (the layers
contract in pyproject.toml, checked in CI by ``lint-imports``):

* ``m2occ.model.network``    the network and its parts: config, backbone, lifting, MMR, FMM, head, rig, voxels,
                       losses, metrics
* ``m2occ.model.data``       datasets (nuScenes-format infos, the synthetic generator) and atomic file writes
* ``m2occ.model.inference``  checkpoints, runtimes, export, ``auto``'s measurement, the predictor
* ``m2occ.model.jobs``       what the long jobs share: their options and the process-group plumbing
* ``m2occ.model.training`` / ``m2occ.model.evaluation``   the training loop and warm start / the paper protocol,
                       batch scoring, the accuracy record (neither imports the other)

At the top: ``m2occ.model.errors`` (the typed errors, imported by every room), ``m2occ.model.predictor`` (the service's and
users' entry point, re-exporting ``m2occ.model.inference.predictor``) and ``m2occ.model.commands`` (the ``m2occ``
subcommands, which import their implementations lazily).
"""
