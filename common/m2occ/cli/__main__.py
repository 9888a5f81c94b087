"""``python -m m2occ.cli``: the ``m2occ`` command."""

from m2occ.cli import run

run()
