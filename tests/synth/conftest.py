from __future__ import annotations

from pathlib import Path

import pytest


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
