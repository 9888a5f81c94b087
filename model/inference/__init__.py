"""Inference: checkpoints (``checkpoint``), the runtimes (``runtime``; their names, torch-free, in ``names``),
the static-graph export and int8 quantisation (``export``), ``auto``'s measurement (``autoselect``) and one
frame's prediction (``predictor``, re-exported as ``m2occ.model.predictor``).

Imports ``m2occ.model.network``, ``m2occ.model.data`` and ``m2occ.model.errors``; never
training, evaluation or the jobs (contract).
This ``__init__`` imports nothing: the command line reads ``names`` without loading torch.
"""
