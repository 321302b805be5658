"""DexGraspBench export: layout, exact keys, shapes and dtypes; round trip through the validator."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from dexonomy_plugins.dexgraspbench.format import KEYS, RootConvention, config_dirname
from dexonomy_plugins.dexgraspbench.writer import export_dexgraspbench
from factory import make_grasp

from dexonomy_core.dataset import DatasetError, DatasetWriter, UnitKey, load_run
from dexonomy_core.so3 import pose_multiply


def _objects(root: Path, *names: str) -> Path:
    for n in names:
        (root / n / "urdf" / "meshes").mkdir(parents=True)
    return root


@pytest.fixture(scope="module")
def allegro():
    from dexonomy_core.hand import load_hand

    return load_hand("allegro")


def _run(tmp_path: Path, joints: tuple[str, ...]) -> Path:
    run = tmp_path / "run"
    meta = {"objects_dir": str(_objects(tmp_path / "objects", "box", "mug")), "hand": "allegro"}
    with DatasetWriter(run, meta=meta) as w:
        w.add_unit(
            UnitKey("box", 0.08),
            [make_grasp(i, success=i != 1, joints=joints) for i in range(3)]
            + [make_grasp(3, reach=1, joints=joints)],
        )
        w.add_unit(UnitKey("mug", 0.11), [make_grasp(10, object_id="mug", scale=0.11, joints=joints)])
    return run


def test_config_dirname() -> None:
    assert [config_dirname(s) for s in (0.05, 0.08, 0.11, 0.2)] == [
        "scale005",
        "scale008",
        "scale011",
        "scale020",
    ]
    assert config_dirname(0.085) == "scale_0.0850"


def test_files_have_exactly_the_protocol_keys_shapes_and_dtypes(tmp_path: Path, allegro) -> None:
    run = _run(tmp_path, tuple(allegro.joint_names))
    out = tmp_path / "export"
    report = export_dexgraspbench(run, out)
    convention = RootConvention.of_hand(allegro)
    rel = sorted(str(p.relative_to(out)) for p in report.files)
    assert rel == [
        "graspdata/box/scale008/0.npy",
        "graspdata/box/scale008/1.npy",
        "graspdata/mug/scale011/0.npy",
    ]
    assert report.ids == ["a0", "a2", "a10"] and set(report.skipped) == {"a1", "a3"}
    ds = load_run(run)
    by_id = {g.id: g for g in ds.grasps()}
    for path, gid in zip(report.files, report.ids, strict=True):
        data = np.load(path, allow_pickle=True).item()
        assert tuple(data) == KEYS
        g = by_id[gid]
        assert isinstance(data["obj_path"], str) and Path(data["obj_path"]).is_absolute()
        assert Path(data["obj_path"]) == (tmp_path / "objects" / g.object_id).resolve()
        assert isinstance(data["obj_scale"], float) and data["obj_scale"] == g.object_scale
        assert data["obj_pose"].dtype == np.float64 and data["obj_pose"].shape == (7,)
        # the object's frame: the object at the origin, the hand where it is relative to it
        np.testing.assert_array_equal(data["obj_pose"], [0, 0, 0, 1, 0, 0, 0])
        for label in ("pregrasp", "grasp", "squeeze"):
            v = data[f"{label}_qpos"]
            assert v.dtype == np.float64 and v.shape == (7 + 16,)
            pose = getattr(g, label)
            # the file holds the hand file's world frame; the root body sits at T_frame_root in it
            root_in_obj = convention.from_file(v)[:7]
            np.testing.assert_allclose(
                pose_multiply(g.T_world_obj, root_in_obj), pose.root_pose, atol=1e-12, err_msg=label
            )
            np.testing.assert_array_equal(v[7:], pose.qpos)
    index = json.loads((out / "export.json").read_text())
    assert index["count"] == 3 and index["files"]["graspdata/mug/scale011/0.npy"] == "a10"


def test_all_grasps_overwrite_and_errors(tmp_path: Path, allegro) -> None:
    run = _run(tmp_path, tuple(allegro.joint_names))
    out = tmp_path / "export"
    export_dexgraspbench(run, out)
    with pytest.raises(DatasetError, match="already holds"):
        export_dexgraspbench(run, out)
    report = export_dexgraspbench(run, out, successes_only=False, overwrite=True)
    assert report.ids == ["a0", "a1", "a2", "a10"] and report.skipped == {"a3": "lacks a pose"}
    assert len(list((out / "graspdata" / "box" / "scale008").glob("*.npy"))) == 3
    with pytest.raises(DatasetError, match="not a prepared object folder"):
        export_dexgraspbench(run, tmp_path / "e2", objects_dir=tmp_path / "nowhere")
    # records whose joints (j0..j15) are not Allegro's MuJoCo joints: refused
    wrong = _run(tmp_path / "wrong", tuple(f"j{i}" for i in range(16)))
    with pytest.raises(DatasetError, match="MuJoCo joints"):
        export_dexgraspbench(wrong, tmp_path / "e3")
    # a hand that cannot load: the export says so instead of writing frames it cannot know
    with pytest.raises(DatasetError, match="cannot be loaded"):
        export_dexgraspbench(run, tmp_path / "e4", hand="no_such_hand")


def test_a_killed_export_is_redone_by_the_same_command(tmp_path: Path, allegro) -> None:
    """What a kill leaves (the in-progress marker, a truncated file, a temporary file) does not
    block the same export again, which writes the very same bytes (issue 25 kill campaign)."""
    from dexonomy_plugins.dexgraspbench.writer import IN_PROGRESS

    run = _run(tmp_path, tuple(allegro.joint_names))
    out = tmp_path / "export"
    export_dexgraspbench(run, out, successes_only=False)
    files = {p: p.read_bytes() for p in sorted((out / "graspdata").rglob("*.npy"))}
    assert not (out / IN_PROGRESS).exists()
    (out / IN_PROGRESS).write_text(str(load_run(run).folder.resolve()) + "\n")
    first = next(iter(files))
    first.write_bytes(files[first][:50])
    (first.parent / ".tmp-9.npy").write_bytes(b"half")
    (out / "export.json").unlink()
    export_dexgraspbench(run, out, successes_only=False)
    assert {p: p.read_bytes() for p in sorted((out / "graspdata").rglob("*.npy"))} == files
    assert (out / "export.json").is_file() and not (out / IN_PROGRESS).exists()
    for _ in range(2):  # a finished export stays protected: a refusal leaves no marker behind
        with pytest.raises(DatasetError, match="already holds"):
            export_dexgraspbench(run, out, successes_only=False)
        assert not (out / IN_PROGRESS).exists()


def test_a_full_disk_names_the_export_folder_and_the_same_export_then_finishes(
    tmp_path: Path, allegro, small_disk
) -> None:
    import shutil

    from dexonomy_core.errors import DexonomyError

    mnt, _ = small_disk
    run = _run(tmp_path, tuple(allegro.joint_names))
    out = mnt / "export"
    filler = mnt / "filler"
    filler.write_bytes(b"x" * (shutil.disk_usage(mnt).free - 2048))
    with pytest.raises(DexonomyError, match="no space left") as err:
        export_dexgraspbench(run, out, successes_only=False)
    assert str(out) in str(err.value) and "MB" in str(err.value)
    assert not list(out.rglob(".tmp-*"))
    filler.unlink()
    report = export_dexgraspbench(run, out, successes_only=False)  # the same command, with space
    assert len(report.files) == 4


# ---------------------------------------------------------------------- round trip through the validator


def test_round_trip_export_read_back_revalidate_same_verdicts(tmp_path: Path) -> None:
    """Validate real Allegro cube grasps, store them, export, read back independently, re-validate."""
    from dexonomy_plugins.dexgraspbench.reader import read_grasp_file
    from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage
    from validate_helpers import allegro_box_grasp, box_vertices, write_object_folder

    from dexonomy_core.hand import load_hand
    from dexonomy_core.records import HandPose, RefinedGrasp, StageVerdict

    hand = load_hand("allegro")
    edge = 0.04
    scale = edge / 2 * math.sqrt(3)
    objects = tmp_path / "objects"
    write_object_folder(objects, "cube", [box_vertices(edge) / scale])
    g = allegro_box_grasp(hand, edge=edge)
    # a world pose that is not the identity for hand and object alike: a frame error cannot hide
    T = np.array([0.3, -0.2, 0.5, math.cos(0.4), 0.0, math.sin(0.4), 0.0])
    away = g["obj_pose"].copy()
    away[0] += 0.15
    cases = {
        "holds": (g["obj_pose"], g["squeeze"]),
        "no_squeeze": (g["obj_pose"], g["grasp"]),
        "away": (away, g["squeeze"]),
    }

    def moved(v: np.ndarray) -> np.ndarray:
        return np.concatenate([pose_multiply(T, v[:7]), v[7:]])

    refined = [
        RefinedGrasp(
            id=name,
            hand="allegro",
            object_id="cube",
            object_scale=scale,
            template="fingertip_wide",
            grasp_type="fingertip",
            T_world_obj=pose_multiply(T, obj),
            joint_names=tuple(hand.joint_names),
            pregrasp=HandPose.from_qpos(moved(g["pregrasp"])),
            grasp=HandPose.from_qpos(moved(g["grasp"])),
            squeeze=HandPose.from_qpos(moved(squeeze)),
        )
        for name, (obj, squeeze) in cases.items()
    ]
    result = MujocoValidateStage({"objects_dir": str(objects)}).run(refined)
    validated = [*result.output, *(d.record for d in result.drops)]
    validated = [v.replace(verdicts=(StageVerdict("align", "warp", True), *v.verdicts)) for v in validated]
    ours = {v.id: v.success for v in validated}
    assert ours["holds"] and not ours["away"]  # both verdicts occur, so agreement means something

    run = tmp_path / "run"
    with DatasetWriter(run, meta={"objects_dir": str(objects), "hand": "allegro"}) as w:
        w.add_unit(UnitKey("cube", scale), validated)
    out = tmp_path / "export"
    report = export_dexgraspbench(run, out, successes_only=False)
    assert sorted(report.ids) == sorted(ours)
    for path in report.files:  # the independent reader accepts every file
        assert read_grasp_file(path).grasp_qpos.shape == (7 + 16,)
    from dexonomy_core.validation import validate  # the reader of `dexonomy validate`, the stage

    file_to_id = dict(zip(report.files, report.ids, strict=True))
    core = validate(out / "graspdata", hand="allegro", friction="normal")
    assert {file_to_id[Path(core.paths[i])]: ok for i, ok in core.verdicts().items()} == ours

    # the test can fail: a root pose off by 3 cm (e.g. a wrong root frame) loses the holding grasp
    holds = report.files[report.ids.index("holds")]
    data = np.load(holds, allow_pickle=True).item()
    for key in ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos"):
        data[key] = np.concatenate(
            [pose_multiply(data[key][:7], np.array([-0.03, 0, 0, 1.0, 0, 0, 0])), data[key][7:]]
        )
    np.save(holds, data)
    (bad,) = validate(holds, hand="allegro", friction="normal").grasps
    assert not bad.success
