"""Batches: ids, clashes, cache, failures.jsonl, stale temporary folders, the CLI and exit status."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
import trimesh
from objects_meshes import FAST, write
from typer.testing import CliRunner

from dexonomy_core.objects import folder as layout
from dexonomy_core.objects.batch import find_inputs, prepare_batch


@pytest.fixture
def inputs(tmp_path: Path) -> Path:
    src = tmp_path / "src"
    write(trimesh.creation.box([0.08, 0.05, 0.03]), src / "a" / "textured.obj")  # id from the folder: "a"
    write(trimesh.creation.icosphere(2, radius=0.04), src / "ball.stl")
    (src / "broken.obj").write_text("this is not a mesh\n")
    (src / "empty.ply").write_bytes(b"")
    (src / "notes.txt").write_text("ignored: not a mesh suffix\n")
    return src


def test_batch_records_failures_and_goes_on(inputs: Path, tmp_path: Path):
    out = tmp_path / "objects"
    result = prepare_batch([inputs], out, params=FAST, in_process=True)
    assert sorted(r["id"] for r in result.ok) == ["a", "ball"]
    assert sorted(r["id"] for r in result.failed) == ["broken", "empty"]
    lines = [json.loads(x) for x in (out / layout.FAILURES).read_text().splitlines()]
    assert {Path(r["source"]).name for r in lines} == {"broken.obj", "empty.ply"}
    assert all(r["reason"] and r["source"] for r in lines)
    assert "empty" in next(r["reason"] for r in lines if r["id"] == "empty")


def test_second_run_is_cached_and_force_redoes(inputs: Path, tmp_path: Path):
    out = tmp_path / "objects"
    prepare_batch([inputs / "ball.stl"], out, params=FAST, in_process=True)
    stamp = (out / "ball" / layout.INFO_PREPARED).stat().st_mtime_ns
    again = prepare_batch([inputs / "ball.stl"], out, params=FAST, in_process=True)
    assert [r["status"] for r in again.records] == ["cached"]
    assert (out / "ball" / layout.INFO_PREPARED).stat().st_mtime_ns == stamp
    other = prepare_batch(
        [inputs / "ball.stl"], out, params=FAST.__class__(**{**FAST.__dict__, "seed": 1}), in_process=True
    )
    assert [r["status"] for r in other.records] == ["ok"]  # new parameters: not a cache hit
    forced = prepare_batch(
        [inputs / "ball.stl"],
        out,
        params=FAST.__class__(**{**FAST.__dict__, "seed": 1}),
        force=True,
        in_process=True,
    )
    assert [r["status"] for r in forced.records] == ["ok"]


def test_changed_source_is_redone(inputs: Path, tmp_path: Path):
    out = tmp_path / "objects"
    prepare_batch([inputs / "ball.stl"], out, params=FAST, in_process=True)
    volume = json.loads((out / "ball" / layout.INFO_PREPARED).read_text())["mass_properties"]["volume"]
    write(trimesh.creation.box([0.04, 0.04, 0.02]), inputs / "ball.stl")
    result = prepare_batch([inputs / "ball.stl"], out, params=FAST, in_process=True)
    assert [r["status"] for r in result.records] == ["ok"] and result.records[0]["id"] == "ball"
    assert (
        json.loads((out / "ball" / layout.INFO_PREPARED).read_text())["mass_properties"]["volume"] != volume
    )


def test_id_clash_gets_a_hash_suffix(tmp_path: Path):
    src = tmp_path / "src"
    write(trimesh.creation.box([0.08, 0.05, 0.03]), src / "x" / "mug.obj")
    write(trimesh.creation.box([0.05, 0.05, 0.05]), src / "y" / "mug.obj")
    result = prepare_batch([src], tmp_path / "objects", params=FAST, in_process=True)
    ids = sorted(r["id"] for r in result.ok)
    assert ids[0] == "mug" and ids[1].startswith("mug-") and len(ids[1]) == len("mug-") + 8
    again = prepare_batch([src], tmp_path / "objects", params=FAST, in_process=True)
    assert sorted(r["id"] for r in again.records) == ids and {r["status"] for r in again.records} == {
        "cached"
    }


def test_stale_temporary_folders_are_removed_and_never_listed(inputs: Path, tmp_path: Path):
    out = tmp_path / "objects"
    stale = out / layout.TMP_DIR / "ball.999999999.deadbeef"  # a killed run's half-written object
    (stale / "mesh").mkdir(parents=True)
    (stale / "mesh" / "simplified.obj").write_text("v 0 0 0\n")
    prepare_batch([inputs / "ball.stl"], out, params=FAST, in_process=True)
    assert not stale.exists()
    assert [o.id for o in layout.list_prepared_objects(out)] == ["ball"]


def test_failure_log_keeps_other_sources_and_drops_fixed_ones(inputs: Path, tmp_path: Path):
    out = tmp_path / "objects"
    prepare_batch([inputs / "broken.obj", inputs / "empty.ply"], out, params=FAST, in_process=True)
    write(trimesh.creation.box([0.05, 0.04, 0.03]), inputs / "broken.obj")  # fixed by the user
    prepare_batch([inputs / "broken.obj"], out, params=FAST, in_process=True)
    names = [Path(json.loads(x)["source"]).name for x in (out / layout.FAILURES).read_text().splitlines()]
    assert names == ["empty.ply"]


def test_find_inputs_reports_missing_paths_and_empty_folders(tmp_path: Path):
    (tmp_path / "nothing").mkdir()
    files, failures = find_inputs([tmp_path / "nope.obj", tmp_path / "nothing"])
    assert files == []
    assert [("no such file" in f["reason"], "no mesh files" in f["reason"]) for f in failures] == [
        (True, False),
        (False, True),
    ]


def test_a_folder_of_raw_meshes_passed_as_prepared_objects_says_to_prepare_it(inputs: Path, tmp_path: Path):
    from dexonomy_core.errors import ObjectError

    with pytest.raises(ObjectError, match="holds no prepared object") as raw:
        layout.prepared_object_records(inputs, only="ball")
    assert f"dexonomy objects prepare {inputs} --out {inputs}_prepared" in str(raw.value)
    with pytest.raises(ObjectError, match="is no folder"):
        layout.prepared_object_records(tmp_path / "missing")
    from dexonomy_core.cli.app import build_app

    listing = CliRunner().invoke(build_app(), ["objects", "list", str(inputs)])
    assert listing.exit_code != 0 and "holds raw meshes" in str(listing.exception or listing.output)


def test_million_faces_fast_variant(tmp_path: Path):
    sphere = trimesh.creation.icosphere(6, radius=0.05)  # 82k faces; the 1.3M-face case is slow below
    result = prepare_batch(
        [write(sphere, tmp_path / "dense.ply")], tmp_path / "objects", params=FAST, in_process=True
    )
    assert [r["status"] for r in result.records] == ["ok"]


@pytest.mark.slow
def test_a_million_faces(tmp_path: Path):
    sphere = trimesh.creation.icosphere(8, radius=0.05)  # 1.31M faces
    rng = np.random.default_rng(0)
    sphere.vertices += rng.normal(scale=1e-5, size=sphere.vertices.shape)
    result = prepare_batch([write(sphere, tmp_path / "huge.ply")], tmp_path / "objects", in_process=True)
    assert [r["status"] for r in result.records] == ["ok"], result.records
    info = layout.load_prepared_object(tmp_path / "objects" / "huge").info
    assert info["source"]["faces"] == len(sphere.faces)
    assert abs(info["quality"]["volume_ratio"] - 1) < 0.02


def test_cli_prepare_list_show_and_exit_status(inputs: Path, tmp_path: Path):
    from dexonomy_core.cli.app import build_app

    app = build_app()
    runner = CliRunner()
    out = tmp_path / "objects"
    shutil.rmtree(out, ignore_errors=True)
    options = ["--out", str(out), "--jobs", "2", "--target-vertices", "600", "--max-pieces", "4"]
    options += ["--coacd-threshold", "0.2", "--quiet"]
    args = ["objects", "prepare", str(inputs / "ball.stl"), str(inputs / "broken.obj"), *options]
    result = runner.invoke(app, args)
    assert result.exit_code == 1, result.output
    assert "1 prepared" in result.output and "1 failed" in result.output
    result = runner.invoke(app, ["objects", "prepare", str(inputs / "ball.stl"), *options])  # cached, exit 0
    assert result.exit_code == 0, result.output
    assert "1 already up to date" in result.output
    listing = runner.invoke(app, ["objects", "list", str(out), "--json"])
    rows = [json.loads(x) for x in listing.output.splitlines()]
    assert {(r["id"], r["status"]) for r in rows} == {("ball", "ok"), ("broken", "failed")}
    assert next(r for r in rows if r["id"] == "broken")["reason"]
    shown = runner.invoke(app, ["objects", "show", str(out), "ball"])
    assert shown.exit_code == 0 and "convex pieces" in shown.output and "repairs" in shown.output
    missing = runner.invoke(app, ["objects", "show", str(out), "bal"])
    assert missing.exit_code != 0
    assert os.path.isdir(out / "ball")


def test_a_repair_that_changes_the_shape_is_printed(tmp_path: Path):
    """A box with a NaN corner loses the triangles at that corner: refused unless
    --accept-repairs, then the batch says what was repaired, per object."""
    import numpy as np
    import trimesh

    from dexonomy_core.cli.app import build_app

    box = trimesh.creation.box(extents=[0.1, 0.1, 0.1])
    v = box.vertices.copy()
    v[0] = np.nan
    src = tmp_path / "nanbox.obj"
    src.write_text(
        "".join(f"v {x} {y} {z}\n" for x, y, z in v)
        + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in box.faces)
    )
    args = ["objects", "prepare", str(src), "--out", str(tmp_path / "o"), "--jobs", "1"]
    refused = CliRunner().invoke(build_app(), args)
    assert refused.exit_code == 1, refused.output  # a corner cut off is past the threshold
    assert "1 of 8 vertices were NaN/inf" in refused.output and "--accept-repairs" in refused.output
    result = CliRunner().invoke(build_app(), [*args, "--accept-repairs"])
    assert result.exit_code == 0, result.output
    assert "repaired nanbox: nonfinite_vertices" in result.output
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["nanbox"]  # no empty .tmp/ left
