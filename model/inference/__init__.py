"""Inference: checkpoints (``checkpoint``), the runtimes (``runtime``; their names, torch-free, in ``names``),
the static-graph export and int8 quantisation (``export``), ``auto``'s measurement (``autoselect``) and one
frame's prediction (``predictor``, re-exported as ``model.predictor``).

Imports ``model.network``, ``model.data`` and ``model.errors``; never training, evaluation or the jobs (contract).
This ``__init__`` imports nothing: the command line reads ``names`` without loading torch.
"""
