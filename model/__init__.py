"""M²-Occ: the network, its data, training, evaluation and inference (no service code).

Rooms, lowest first; each may import the ones below it and ``model.errors``, never one above (the layers
contract in pyproject.toml, checked in CI by ``lint-imports``):

* ``model.network``    the network and its parts: config, backbone, lifting, MMR, FMM, head, rig, voxels,
                       losses, metrics
* ``model.data``       datasets (nuScenes-format infos, the synthetic generator) and atomic file writes
* ``model.inference``  checkpoints, runtimes, export, ``auto``'s measurement, the predictor
* ``model.jobs``       what the long jobs share: their options and the process-group plumbing
* ``model.training`` / ``model.evaluation``   the training loop and warm start / the paper protocol,
                       batch scoring, the accuracy record (neither imports the other)

At the top: ``model.errors`` (the typed errors, imported by every room), ``model.predictor`` (the service's and
users' entry point, re-exporting ``model.inference.predictor``) and ``model.commands`` (the ``m2occ``
subcommands, which import their implementations lazily).
"""
