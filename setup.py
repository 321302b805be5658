"""Package discovery for the layout of the design card.

``plugins/``, ``hands/`` and ``taxonomy/`` sit at the top of the repository and are installed as
``dexonomy_plugins`` and as package data under ``dexonomy_core.bundled``; the mapping is in
pyproject.toml (``package-dir``), the package list is computed here so new plugins need no edit.
"""

from pathlib import Path

from setuptools import find_namespace_packages, setup

HERE = Path(__file__).parent


def _packages(folder: str, prefix: str) -> list[str]:
    found = find_namespace_packages(where=str(HERE / folder), exclude=["*__pycache__*"])
    return [prefix] + [f"{prefix}.{p}" for p in found]


packages = (
    _packages("dexonomy_core", "dexonomy_core")
    + _packages("plugins", "dexonomy_plugins")
    + _packages("hands", "dexonomy_core.bundled.hands")
    + _packages("taxonomy", "dexonomy_core.bundled.taxonomy")
)

setup(packages=packages)
