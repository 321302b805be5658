"""Fixtures of the refinement tests: real hands (loaded once) and refiners."""

from __future__ import annotations

from typing import Any

import pytest


@pytest.fixture(scope="session")
def allegro() -> Any:
    from dexonomy_core.hand import load_hand

    return load_hand("allegro")


@pytest.fixture(scope="session")
def shadow() -> Any:
    from dexonomy_core.hand import load_hand

    return load_hand("shadow")


@pytest.fixture(scope="session")
def allegro_refiner(allegro: Any) -> Any:
    from dexonomy_plugins.refine_mujoco.engine import Refiner

    return Refiner(allegro)
