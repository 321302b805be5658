"""Versions of the software a run used: one place for runs, datasets and prepared objects."""

from __future__ import annotations

import functools
import importlib.metadata
import platform
import subprocess
import sys
from collections.abc import Iterable
from pathlib import Path

VERSION_PACKAGES = (
    "dexonomy",
    "numpy",
    "scipy",
    "pydantic",
    "pluggy",
    "mujoco",
    "mujoco-menagerie",
    "mujoco-warp",
    "warp-lang",
    "pin",
    "coal",
    "mink",
    "trimesh",
    "coacd",
    "manifold3d",
    "daqp",
    "mcap",
)
"""Distributions whose versions a run records (read from metadata: nothing is imported)."""


def package_versions(dists: Iterable[str]) -> dict[str, str]:
    """Distribution name -> installed version (``"not installed"`` if absent), from metadata."""
    out = {}
    for dist in dists:
        try:
            out[dist] = importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            out[dist] = "not installed"
    return out


def _git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=2, check=False
        )
    except (OSError, subprocess.SubprocessError):
        return ""
    return out.stdout.strip() if out.returncode == 0 else ""


@functools.lru_cache(maxsize=1)
def versions() -> dict[str, str]:
    """Versions of Python, the platform, the dexonomy source commit and :data:`VERSION_PACKAGES`.

    Read from distribution metadata (no heavy import); a package that is not installed is
    recorded as ``"not installed"``. Cached per process.
    """
    out = {"python": sys.version.split()[0], "platform": platform.platform()}
    out.update(package_versions(VERSION_PACKAGES))
    commit = _git_commit()
    if commit:
        out["dexonomy_git_commit"] = commit
    return out
