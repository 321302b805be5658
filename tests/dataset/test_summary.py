"""summarise_run on hand-made records: every key, values worked out by hand."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from factory import make_grasp

from dexonomy_core import metrics as M
from dexonomy_core.dataset import SUMMARY_KEYS, DatasetWriter, UnitKey, load_run, summarise_run, write_summary
from dexonomy_core.dataset.summary import PER_TYPE_KEYS


def _run(tmp_path: Path) -> Path:
    """2 objects x 2 scales tried; successes only on (box, 0.08); two grasp types."""
    m = [
        {"cln": 4.0, "cdc_mm": 0.1, "pd_mm": 0.0, "spd_mm": 0.0},
        {"cln": 5.0, "cdc_mm": 0.3, "pd_mm": 0.5, "spd_mm": 0.2},
        {"cln": 3.0, "cdc_mm": 0.8, "pd_mm": 1.5, "spd_mm": 0.0},
    ]
    box = [
        make_grasp(0, metrics=m[0]),  # success, fingertip
        make_grasp(1, metrics=m[1]),  # success, fingertip
        make_grasp(2, metrics=m[2], grasp_type="1_large_diameter", template="1_large_diameter"),  # success
        make_grasp(3, success=False, metrics={"cln": 9.0, "cdc_mm": 9.0, "pd_mm": 9.0, "spd_mm": 9.0}),
        make_grasp(4, reach=1),
    ]
    mug = [make_grasp(5, object_id="mug", reach=1), make_grasp(6, object_id="mug", success=False)]
    meta = {
        "hand": "allegro",
        "type": {"id": "fingertip,1", "slugs": ["fingertip", "1_large_diameter"]},
        "friction": "normal",
        "seed": 7,
        "attempts_per_object_scale": 5,
        "object_scales": 4,
        "versions": {"mujoco": "x"},
    }
    stats = {
        "stage_counts": {
            "align:warp": {"in": 1000, "out": 5},
            "refine:mujoco": {"in": 5, "out": 4},
            "validate:mujoco": {"in": 4, "out": 3},
        },
        "seconds_by_stage": {"align:warp": 1.0, "refine:mujoco": 1.5, "validate:mujoco": 2.0},
        "peak_rss_mb": 300.0,
    }
    with DatasetWriter(tmp_path, meta=meta) as w:
        w.add_unit(UnitKey("box", 0.08), box, stats=stats)
        w.add_unit(
            UnitKey("box", 0.11),
            [],
            stats={
                "stage_counts": {"align:warp": {"in": 1000, "out": 0}},
                "seconds_by_stage": {"align:warp": 0.5},
                "peak_rss_mb": 320.0,
            },
        )
        w.add_unit(UnitKey("mug", 0.08), mug, stats={"seconds_by_stage": {"validate:mujoco": 1.0}})
        w.add_unit(UnitKey("mug", 0.11), [])
    return tmp_path


def test_summary_keys_and_values(tmp_path: Path) -> None:
    s = summarise_run(_run(tmp_path))
    assert set(SUMMARY_KEYS) <= set(s)
    assert s["attempts_requested"] == 20
    assert s["attempts"] == 7 and s["successes"] == 3
    assert s["gsr"] == pytest.approx(3 / 7) and s["gsr_requested"] == pytest.approx(3 / 20)
    assert s["osr"] == pytest.approx(1 / 4)  # 4 object-scales tried (two with no attempts), one succeeded
    assert s["objects_tried"] == 4 and s["objects_succeeded"] == 1
    # where the OSR is lost: the two object-scales without an attempt are rows with 0 attempts
    assert [(r["object"], r["scale"], r["attempts"], r["successes"]) for r in s["per_object_scale"]] == [
        ("box", 0.08, 5, 3),
        ("box", 0.11, 0, 0),
        ("mug", 0.08, 2, 0),
        ("mug", 0.11, 0, 0),
    ]
    # contact metrics over the 3 successes only (the failure's 9s are ignored)
    assert s["cln_mean"] == pytest.approx(4.0)
    assert s["cdc_median_mm"] == pytest.approx(0.3) and s["cdc_mean_mm"] == pytest.approx(0.4)
    assert s["pd_max_mm"] == pytest.approx(1.5) and s["pd_mean_mm"] == pytest.approx(2.0 / 3)
    assert s["spd_max_mm"] == pytest.approx(0.2)
    assert s["stage_counts"] == {
        "align:warp": {"in": 2000, "out": 5},
        "refine:mujoco": {"in": 5, "out": 4},
        "validate:mujoco": {"in": 4, "out": 3},
    }
    assert s["seconds_by_stage"] == {"align:warp": 1.5, "refine:mujoco": 1.5, "validate:mujoco": 3.0}
    assert s["attempts_per_second"] == pytest.approx(7 / 3.0)  # validation excluded
    assert s["validated"] == 5 and s["validated_per_second"] == pytest.approx(5 / 3.0)
    assert s["peak_rss_mb"] == 320.0
    assert (s["hand"], s["friction"], s["seed"], s["versions"]) == ("allegro", "normal", 7, {"mujoco": "x"})
    assert s["type"] == {
        "id": "fingertip,1",
        "slugs": ["fingertip", "1_large_diameter"],
        "skipped_without_templates": [],
    }
    assert list(s["per_type"]) == ["1_large_diameter", "fingertip"]  # numbered types first
    assert s["failed_at"] == {"refine": 2, "validate": 2}
    ft, ld = s["per_type"]["fingertip"], s["per_type"]["1_large_diameter"]
    assert set(PER_TYPE_KEYS) == set(ft)
    assert (ft["attempts"], ft["successes"], ld["attempts"], ld["successes"]) == (6, 2, 1, 1)
    assert ft["gsr"] == pytest.approx(2 / 6) and ld["gsr"] == 1.0
    assert ft["gsr_requested"] == pytest.approx(2 / 10) and ld["gsr_requested"] == pytest.approx(1 / 10)
    assert ft["osr"] == ld["osr"] == pytest.approx(1 / 4)
    assert ft["cln_mean"] == pytest.approx(4.5) and ld["cln_mean"] == pytest.approx(3.0)


def test_diversity_uses_the_metric_on_object_frame_features(tmp_path: Path) -> None:
    from dexonomy_core.so3 import pose_inverse, pose_multiply

    run = _run(tmp_path)
    ok = [g for g in load_run(run).grasps() if g.success]
    T = np.array([pose_multiply(pose_inverse(g.T_world_obj), g.grasp.root_pose) for g in ok])
    want = M.diversity(M.diversity_features(T[:, :3], T[:, 3:], np.array([g.grasp.qpos for g in ok])))
    assert summarise_run(run)["diversity"] == pytest.approx(want)
    assert 0 < want <= 1


def test_records_in_memory_and_no_successes(tmp_path: Path) -> None:
    s = summarise_run(
        [make_grasp(0, success=False), make_grasp(1, reach=1)], meta={"attempts_per_object_scale": 4}
    )
    assert (s["attempts"], s["successes"], s["gsr"], s["osr"], s["attempts_requested"]) == (2, 0, 0.0, 0.0, 4)
    assert s["cln_mean"] is None and s["pd_max_mm"] is None and s["diversity"] is None
    assert s["attempts_per_second"] is None  # no timings recorded
    assert s["stage_counts"]["refine:mujoco"] == {"in": 2, "out": 1}  # from the verdicts
    json.dumps(s, allow_nan=False)  # strict JSON


def test_write_summary_is_strict_json(tmp_path: Path) -> None:
    path = write_summary(_run(tmp_path))
    data = json.loads(path.read_text())
    assert data["successes"] == 3 and path.name == "summary.json"


def test_a_run_in_progress_says_how_many_units_are_finished(tmp_path: Path) -> None:
    from rich.console import Console

    from dexonomy_core.cli.stats import render_summary

    run = _run(tmp_path)
    manifest_path = next(run.rglob("manifest.json"))
    manifest = json.loads(manifest_path.read_text())
    manifest["meta"]["units_planned"] = 8  # 4 object-scales x 2 epochs, 4 of them finished
    manifest_path.write_text(json.dumps(manifest))
    s = summarise_run(run)
    assert (s["units_finished"], s["units_planned"]) == (4, 8)
    console = Console(width=120, record=True)
    console.print(render_summary(s))
    assert "4 of 8 — not complete" in console.export_text()
    s["units_planned"] = 4
    console = Console(width=120, record=True)
    console.print(render_summary(s))
    assert "not complete" not in console.export_text()
