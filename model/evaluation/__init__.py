"""Evaluation: the paper protocol (``evaluate``), batch scoring of recorded datasets in or out of process
(``score``) and the per-runtime accuracy record ``auto`` relies on (``accuracy``).

Imports the network, data, inference and jobs; never training (contract).
"""
