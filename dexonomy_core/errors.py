"""One root error for the framework; every domain error says what was wrong and what to do.

The CLI prints ``str(error)`` as one line (no traceback unless ``DEXONOMY_DEBUG=1``).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterable


class DexonomyError(Exception):
    """Root of every error the framework raises on purpose.

    Args:
        what: what is wrong, naming the file / field / value concerned.
        fix: what the user should do about it (optional but strongly encouraged).
    """

    def __init__(self, what: str, fix: str | None = None) -> None:
        self.what = what
        self.fix = fix
        super().__init__(what if not fix else f"{what} — {fix}")


class ConfigError(DexonomyError):
    """A configuration value (CLI option, YAML field, stage config) is invalid."""


class HandDescriptionError(DexonomyError):
    """A hand description (``hand.yaml``) is invalid or disagrees with its MJCF model."""


class AssetError(DexonomyError):
    """A model asset could not be found, downloaded or verified."""


class TaxonomyError(DexonomyError):
    """A grasp-type id or the taxonomy file is invalid."""


class TemplateError(DexonomyError):
    """A grasp template is invalid."""


class ObjectError(DexonomyError):
    """An object mesh could not be prepared or loaded."""


class PluginError(DexonomyError):
    """A plugin failed to load or registered something invalid."""


class StageError(DexonomyError):
    """A pipeline stage was misconfigured or failed."""


class UnknownNameError(DexonomyError, KeyError):
    """A name was looked up that does not exist; the message lists the valid names."""

    def __init__(self, kind: str, name: str, valid: Iterable[str], fix: str | None = None) -> None:
        valid_sorted = sorted(valid)
        shown = ", ".join(valid_sorted) if valid_sorted else "(none registered)"
        if not valid_sorted and os.environ.get("DEXONOMY_DISABLE_PLUGINS"):
            shown += f"; DEXONOMY_DISABLE_PLUGINS={os.environ['DEXONOMY_DISABLE_PLUGINS']} disables plugins"
        close = _closest(name, valid_sorted)
        hint = f"did you mean {close!r}? " if close else ""
        super().__init__(f"unknown {kind} {name!r}", fix or f"{hint}valid {kind}s: {shown}")
        self.kind = kind
        self.name = name
        self.valid = valid_sorted

    def __str__(self) -> str:  # KeyError would otherwise repr() the message
        return Exception.__str__(self)


def _closest(name: str, valid: list[str]) -> str | None:
    import difflib

    matches = difflib.get_close_matches(name, valid, n=1, cutoff=0.6)
    return matches[0] if matches else None


def disk_full_error(folder: str | os.PathLike[str], needed_bytes: int | None = None) -> DexonomyError:
    """ "No space left" as one error naming ``folder``, the space needed if known and what is free."""
    import shutil

    free = ""
    with contextlib.suppress(OSError):
        free = f"{shutil.disk_usage(folder).free / 1e6:.3g} MB free"
    needed = f"about {needed_bytes / 1e6:.3g} MB needed" if needed_bytes is not None else ""
    detail = ", ".join(x for x in (needed, free) if x)
    return DexonomyError(
        f"{folder}: no space left on the device" + (f" ({detail})" if detail else ""),
        "free some space there (or write elsewhere), then run the same command again: finished work is kept",
    )


def is_disk_full(exc: BaseException) -> bool:
    """Whether an error is "no space left on the device" (or a full quota)."""
    import errno

    return isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT)
