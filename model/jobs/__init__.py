"""What the long-running jobs (train, eval, score) share: their option dataclasses (``options``, torch-free) and
the process-group plumbing of data-parallel runs (``distributed``).

Imports ``m2occ.model.inference.names`` and ``m2occ.model.errors`` only.
"""
