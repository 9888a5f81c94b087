"""The one base class of errors a user can fix: a bad flag, variable, input file or setting.

``field`` names what is wrong (a flag ``--data``, a variable ``M2OCC_HTTP_PORT``, a dotted input path
``cameras[2].intrinsics``); the ``m2occ`` command prints ``m2occ <command>: <field>: <message>`` and
exits 2, never a traceback. The model's errors (``m2occ.model.errors.M2OccError``) derive from it.
"""

from __future__ import annotations


class UsageError(Exception):
    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message
