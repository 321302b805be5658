"""`dexonomy export parquet`: judged by the readers ML users run (pandas, polars, pyarrow), on a
run written by the dataset writer and on a real build."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from factory import make_grasp

from dexonomy_core.dataset import DatasetWriter, UnitKey, load_run
from dexonomy_core.errors import ConfigError
from dexonomy_core.export import export

pd = pytest.importorskip("pandas")
pl = pytest.importorskip("polars")


def _run(tmp_path: Path) -> Path:
    run = tmp_path / "run"
    with DatasetWriter(run, meta={"hand": "allegro"}) as w:
        w.add_unit(
            UnitKey("box", 0.08), [make_grasp(i, success=i != 1, metrics={"cln": i}) for i in range(3)]
        )
        w.add_unit(UnitKey("mug", 0.11), [make_grasp(10, object_id="mug", scale=0.11, reach=1)])
        w.add_unit(
            UnitKey("mug", 0.11, epoch=1),
            [make_grasp(11, object_id="mug", scale=0.11, grasp_type="17_index_finger_extension")],
        )
    return run


def test_every_grasp_is_one_row_that_pandas_and_polars_read_as_written(tmp_path: Path) -> None:
    run = _run(tmp_path)
    report = export("parquet", run, tmp_path / "pq", successes_only=False)
    assert report.grasps == 5 and len(report.files) == 2  # a file per hand and type
    df = pd.read_parquet(tmp_path / "pq").sort_values("id").reset_index(drop=True)
    records = {g.id: g for g in load_run(run).grasps()}
    assert sorted(df["id"]) == sorted(records) and set(df["hand"]) == {"allegro"}
    assert set(df["grasp_type"]) == {"fingertip", "17_index_finger_extension"}
    for _, row in df.iterrows():
        g = records[row["id"]]
        assert row["success"] == g.success and row["object_scale"] == g.object_scale
        np.testing.assert_array_equal(np.stack(row["T_world_obj"]), g.T_world_obj)
        if g.grasp is None:
            assert row["grasp_qpos"] is None and row["failed_stage"] == "refine"
        else:
            np.testing.assert_array_equal(np.asarray(row["grasp_qpos"]), g.grasp.qpos)
            np.testing.assert_array_equal(np.stack(row["squeeze_root_pose"]), g.squeeze.root_pose)
            assert [c["link"] for c in row["contacts"]] == [c.link for c in g.contacts]
    fingertip = df[df["grasp_type"] == "fingertip"]
    assert sorted(fingertip["metric_cln"].dropna()) == [0.0, 1.0, 2.0]
    lazy = pl.scan_parquet(tmp_path / "pq" / "**" / "*.parquet", hive_partitioning=True)
    assert lazy.filter(pl.col("success")).select(pl.len()).collect().item() == sum(
        g.success for g in records.values()
    )
    import pyarrow.parquet as pq

    schema = pq.read_schema(report.files[0])
    assert json.loads(schema.metadata[b"joint_names"]) == list(next(iter(records.values())).joint_names)


def test_successes_only_by_default_and_a_used_folder_is_refused(tmp_path: Path) -> None:
    run = _run(tmp_path)
    out = tmp_path / "pq"
    cli = [sys.executable, "-m", "dexonomy_core", "export", "parquet", str(run), "--out", str(out)]
    first = subprocess.run(cli, capture_output=True, text=True)
    assert first.returncode == 0, first.stderr
    assert len(pd.read_parquet(out)) == 3 and "(3 grasps)" in first.stdout
    again = subprocess.run(cli, capture_output=True, text=True)
    assert again.returncode != 0 and "not empty" in again.stderr and "Traceback" not in again.stderr
    with pytest.raises(ConfigError, match="not a run or build"):
        export("parquet", tmp_path, tmp_path / "other")


def test_a_build_exports_as_one_table(tmp_path: Path, demo_objects: Path) -> None:
    from dexonomy_core.build import BuildPlan, build, iter_grasps

    plan = BuildPlan(
        hands=["allegro"], types=["fingertip"], objects=[str(demo_objects)], scales=[0.04], attempts=3
    )
    build(plan, tmp_path / "ds")
    export("parquet", tmp_path / "ds", tmp_path / "pq", successes_only=False)
    df = pl.read_parquet(tmp_path / "pq" / "**" / "*.parquet", hive_partitioning=True)
    assert sorted(df["id"].to_list()) == sorted(g.id for g in iter_grasps(tmp_path / "ds"))
    assert set(df["object_id"].to_list()) <= {"sphere", "cylinder"}


def test_hugging_face_datasets_loads_the_flat_export_whole(tmp_path: Path, monkeypatch) -> None:
    datasets = pytest.importorskip("datasets")
    monkeypatch.setenv("HF_DATASETS_OFFLINE", "1")
    monkeypatch.setenv("HF_HOME", str(tmp_path / "hf"))
    run = _run(tmp_path)
    report = export("parquet-flat", run, tmp_path / "pq", successes_only=False)
    assert sorted(p.name for p in report.files) == [
        "allegro__17_index_finger_extension.parquet",
        "allegro__fingertip.parquet",
    ]
    records = {g.id: g for g in load_run(run).grasps()}
    ds = datasets.load_dataset(
        "parquet", data_dir=str(tmp_path / "pq"), split="train", cache_dir=str(tmp_path / "c")
    )
    assert sorted(ds["id"]) == sorted(records) and ds.num_rows == 5
    assert {(r["id"], r["hand"], r["grasp_type"]) for r in ds} == {
        (g.id, g.hand, g.grasp_type) for g in records.values()
    }
    row = next(r for r in ds if r["id"] == "a0")
    np.testing.assert_allclose(np.asarray(row["grasp_qpos"]), records["a0"].grasp.qpos)
    assert [c["link"] for c in row["contacts"]] == [c.link for c in records["a0"].contacts]
    assert sorted(pd.read_parquet(tmp_path / "pq")["id"]) == sorted(records)  # plain readers too
