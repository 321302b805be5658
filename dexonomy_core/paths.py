"""Where the bundled data lives: ``hands/`` and ``taxonomy/`` of the repository.

In a source checkout (or an editable install) they are the top-level folders; in a built wheel
they are installed as ``dexonomy_core.bundled.hands`` / ``dexonomy_core.bundled.taxonomy``.
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent


def bundled_dir(name: str) -> Path:
    """The folder of bundled data ``name`` (``"hands"`` or ``"taxonomy"``)."""
    try:
        spec = importlib.util.find_spec(f"dexonomy_core.bundled.{name}")
    except ModuleNotFoundError:
        spec = None
    if spec is not None and spec.submodule_search_locations:
        for location in spec.submodule_search_locations:
            if Path(location).is_dir():
                return Path(location)
    candidate = REPO_ROOT / name
    if candidate.is_dir():
        return candidate
    raise FileNotFoundError(f"bundled folder {name!r} not found (looked in the package and {REPO_ROOT})")


def cache_dir() -> Path:
    """The user cache for downloaded assets (``DEXONOMY_CACHE_DIR``, else XDG cache)."""
    env = os.environ.get("DEXONOMY_CACHE_DIR")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "dexonomy"
