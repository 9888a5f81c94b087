"""Training: the loop (``train``: recipes, random view masking, AMP, DDP, resumable runs) and warm start from a
checkpoint (``warm_start``, ``m2occ train --init``).

Imports the network, data, inference (checkpoints) and jobs; never evaluation (contract).
"""
