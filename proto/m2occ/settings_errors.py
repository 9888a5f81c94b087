"""Turn a pydantic-settings validation error into a ``UsageError`` naming the variable (or flag) at fault."""

from __future__ import annotations

from m2occ.errors import UsageError


def usage_error(exc: Exception, settings_cls: type, flags: dict[str, str] | None = None) -> UsageError:
    """``exc`` (pydantic ValidationError) of ``settings_cls`` -> UsageError("M2OCC_HTTP_PORT", "...").

    ``flags`` maps field names given on the command line to their flag (``--http-port``): a bad
    value given as a flag is named by the flag, else by the environment variable.
    """
    errors = getattr(exc, "errors", None)
    if not callable(errors):
        return UsageError("settings", str(exc))
    first = errors()[0]
    loc = first.get("loc") or ("settings",)
    name = str(loc[0])
    prefix = settings_cls.model_config.get("env_prefix", "")
    where = (flags or {}).get(name) or f"{prefix}{name}".upper()
    value = first.get("input")
    shown = f" (got {value!r})" if value is not None and not isinstance(value, dict) else ""
    return UsageError(where, f"{first.get('msg', 'invalid value')}{shown}")
