"""Fixtures of the validation tests: real hands from the bundled descriptions, trimesh objects."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def allegro():
    from dexonomy_core.hand import load_hand

    return load_hand("allegro")


@pytest.fixture(scope="session")
def shadow():
    from dexonomy_core.hand import load_hand

    return load_hand("shadow")
