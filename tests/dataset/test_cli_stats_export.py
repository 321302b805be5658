"""``dexonomy stats`` and ``dexonomy export dexgraspbench`` on a hand-made run."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from factory import make_grasp
from typer.testing import CliRunner

from dexonomy_core.cli import export as export_cli
from dexonomy_core.cli import stats as stats_cli
from dexonomy_core.dataset import DatasetWriter, UnitKey


def _app() -> typer.Typer:
    app = typer.Typer()

    @app.callback()
    def _root() -> None: ...

    stats_cli.register(app)
    export_cli.register(app)
    return app


def _run(tmp_path: Path) -> Path:
    meta = {
        "hand": "allegro",
        "type": {"id": "fingertip", "slugs": ["fingertip"]},
        "friction": "normal",
        "seed": 1,
        "attempts_per_object_scale": 4,
    }
    with DatasetWriter(tmp_path / "run", meta=meta) as w:
        w.add_unit(
            UnitKey("box", 0.08),
            [make_grasp(i, success=i % 2 == 0) for i in range(4)],
            stats={
                "seconds_by_stage": {"align:warp": 2.0, "validate:mujoco": 1.0},
                "stage_counts": {"align:warp": {"in": 100, "out": 4}},
            },
        )
    return tmp_path / "run"


def test_stats_table_json_and_write(tmp_path: Path) -> None:
    run = _run(tmp_path)
    res = CliRunner().invoke(_app(), ["stats", str(run)], env={"COLUMNS": "160"})
    assert res.exit_code == 0, res.output
    assert (
        "GSR" in res.output
        and "50.00 %" in res.output
        and "align:warp" in res.output
        and "fingertip" in res.output
    )
    assert "per object-scale" not in res.output
    res = CliRunner().invoke(_app(), ["stats", str(run), "--per-object"], env={"COLUMNS": "160"})
    assert res.exit_code == 0, res.output
    assert "0 of 1 object-scales without a success" in res.output
    assert "2/4" in res.output
    res = CliRunner().invoke(_app(), ["stats", str(run), "--json", "--write"])
    assert res.exit_code == 0, res.output
    data = json.loads(res.output)
    assert data["successes"] == 2 and data["attempts_per_second"] == 2.0
    assert json.loads((run / "summary.json").read_text()) == data


def test_stats_of_a_folder_without_a_dataset_fails_in_one_line(tmp_path: Path) -> None:
    from dexonomy_core.dataset import DatasetError

    res = CliRunner().invoke(_app(), ["stats", str(tmp_path)])
    assert res.exit_code != 0 and isinstance(res.exception, DatasetError)


def test_export_command(tmp_path: Path) -> None:
    from dexonomy_core.hand import load_hand

    joints = tuple(load_hand("allegro").joint_names)
    (tmp_path / "objects" / "box" / "urdf" / "meshes").mkdir(parents=True)
    with DatasetWriter(tmp_path / "run2", meta={"hand": "allegro"}) as w:
        w.add_unit(UnitKey("box", 0.08), [make_grasp(i, success=i != 1, joints=joints) for i in range(3)])
    args = [
        "export",
        "dexgraspbench",
        str(tmp_path / "run2"),
        "--out",
        str(tmp_path / "x"),
        "--objects",
        str(tmp_path / "objects"),
    ]
    res = CliRunner().invoke(_app(), args)
    assert res.exit_code == 0, res.output
    assert "wrote 2 files" in res.output and "1 skipped: 1 not a success" in res.output
    assert "--all exports every grasp" in res.output
    assert sorted(p.name for p in (tmp_path / "x" / "graspdata" / "box" / "scale008").iterdir()) == [
        "0.npy",
        "1.npy",
    ]
    # the factory's default joints (j0..j15) are not Allegro's: refused, naming the problem
    run = _run(tmp_path)
    res = CliRunner().invoke(_app(), [*args[:2], str(run), "--out", str(tmp_path / "y"), *args[5:]])
    assert res.exit_code != 0 and "MuJoCo joints" in str(res.exception)
