"""Shared test set-up.

Offline asset roots: where ``../shared`` exists beside the checkout (the developers' machines
and CI), point ``MENAGERIE_ROOT`` and ``DEXONOMY_ASSETS`` at it unless already set. Tests that
need the YCB scans use the ``ycb_dir`` fixture, which skips cleanly when they are absent.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
SHARED = REPO_ROOT.parent / "shared"

if (SHARED / "menagerie").is_dir():
    os.environ.setdefault("MENAGERIE_ROOT", str(SHARED / "menagerie"))
if (SHARED / "assets").is_dir():
    os.environ.setdefault("DEXONOMY_ASSETS", str(SHARED / "assets"))
os.environ.setdefault("WARP_CACHE_PATH", str(Path.home() / ".cache" / "dexonomy-warp-tests"))


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False, help="also run tests marked slow")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if config.getoption("--runslow") or "slow" in (config.getoption("-m") or ""):
        return
    skip_slow = pytest.mark.skip(reason="slow: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip_slow)


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    if not SHARED.is_dir():
        pytest.skip("../shared is not present on this machine")
    return SHARED


@pytest.fixture(scope="session")
def ycb_dir(shared_dir: Path) -> Path:
    path = shared_dir / "objects" / "ycb"
    if not path.is_dir():
        pytest.skip("../shared/objects/ycb is not present")
    return path


@pytest.fixture(scope="session")
def demo_objects(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A sphere and a cylinder prepared with the real pipeline (shared by the synth tests)."""
    import trimesh

    from dexonomy_core.objects.batch import prepare_batch

    root = tmp_path_factory.mktemp("synth_objects")
    src = root / "src"
    src.mkdir()
    trimesh.creation.icosphere(subdivisions=3, radius=0.04).export(src / "sphere.obj")
    trimesh.creation.cylinder(radius=0.03, height=0.1, sections=48).export(src / "cylinder.obj")
    out = root / "objects"
    result = prepare_batch([src], out, jobs=1, in_process=True)
    assert all(r.get("status") in ("ok", "cached") for r in result.records), result.records
    return out


@pytest.fixture(scope="session")
def shadow_tendon(tmp_path_factory: pytest.TempPathFactory):
    """The Shadow hand as Menagerie actuates it: J1+J2 of each finger on one tendon actuator (18
    actuators for 22 joints). The bundled description replaces those four by one actuator per
    joint; this keeps the fewer-actuators-than-joints paths tested on a real tendon model."""
    import yaml

    from dexonomy_core.hand import load_hand

    data = yaml.safe_load((REPO_ROOT / "hands" / "shadow" / "hand.yaml").read_text())
    data.pop("actuators", None)
    folder = tmp_path_factory.mktemp("shadow_tendon")
    (folder / "hand.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    return load_hand(folder / "hand.yaml")
