"""Batches over processes, the DexGraspBench reader, and the validate:mujoco stage."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from dexonomy_plugins.dexgraspbench.format import RootConvention
from dexonomy_plugins.dexgraspbench.reader import read_grasp_file
from dexonomy_plugins.validate_mujoco.batch import ValidationJob, validate_jobs
from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage
from validate_helpers import allegro_box_grasp, box_vertices, refined_grasp, write_object_folder

from dexonomy_core.conformance import StageConformance
from dexonomy_core.records.grasp import HandPose, RefinedGrasp
from dexonomy_core.validation import validate

EDGE = 0.04
SCALE = EDGE / 2 * math.sqrt(3)  # the normalised cube has an AABB diagonal of 2


@pytest.fixture(scope="module")
def cube_folder(tmp_path_factory):
    root = tmp_path_factory.mktemp("objects")
    return write_object_folder(root, "cube", [box_vertices(EDGE) / SCALE])


@pytest.fixture(scope="module")
def grasps(allegro):
    """A holding grasp, the same with squeeze = grasp, and the cube out of the hand."""
    g = allegro_box_grasp(allegro, edge=EDGE)
    away = g["obj_pose"].copy()
    away[0] += 0.15
    return {
        "holds": g,
        "no_squeeze": {**g, "squeeze": g["grasp"]},
        "away": {**g, "obj_pose": away},
    }


def write_dexgraspbench(root, folder, grasps):
    """Root-body poses written the way DexGraspBench places the hand (its file's world frame)."""
    from dexonomy_core.hand import load_hand

    to_file = RootConvention.of_hand(load_hand("allegro")).to_file
    paths = {}
    for i, (name, g) in enumerate(grasps.items()):
        path = root / "graspdata" / "cube" / f"scale{round(SCALE * 100):03d}" / f"{i}.npy"
        path.parent.mkdir(parents=True, exist_ok=True)
        np.save(
            path,
            {
                "obj_path": str(folder),
                "obj_scale": SCALE,
                "obj_pose": g["obj_pose"],
                "pregrasp_qpos": to_file(g["pregrasp"]),
                "grasp_qpos": to_file(g["grasp"]),
                "squeeze_qpos": to_file(g["squeeze"]),
            },
        )
        paths[name] = path
    return paths


def test_dexgraspbench_files_are_judged_like_the_validator(tmp_path, cube_folder, grasps):
    """Files read by the dexgraspbench reader get the verdicts of the validator run directly on
    the same poses, each file under its path-derived id."""
    paths = write_dexgraspbench(tmp_path, cube_folder, grasps)
    g = read_grasp_file(paths["holds"])
    assert g.obj_path == cube_folder and g.grasp_qpos.shape == (23,)
    report = validate(tmp_path / "graspdata", hand="allegro", friction="normal")
    by_path = {Path(report.paths[g.id]): g for g in report.grasps}
    direct = validate_jobs(
        [
            ValidationJob(n, "allegro", str(cube_folder), SCALE, g["obj_pose"], g["pregrasp"], g["grasp"], g["squeeze"])
            for n, g in grasps.items()
        ],
        MujocoValidateConfig(force_frame="world"),
    )  # fmt: skip
    for (name, path), outcome in zip(paths.items(), direct, strict=True):
        judged = by_path[path]
        assert judged.validation is not None and judged.validation.success == outcome.success, name
        assert judged.id == f"cube/{path.parent.name}/{path.stem}"
    assert by_path[paths["holds"]].success and not by_path[paths["no_squeeze"]].success
    away = by_path[paths["away"]].failed_stage
    assert away is not None and away.filter == "displacement"


def test_core_validate_judges_files_through_the_registered_stage_and_reader(tmp_path, cube_folder, grasps):
    """`dexonomy_core.validation.validate` reads the files with the registered dexgraspbench
    reader and judges them with the registered validate stage: the verdicts of the direct
    file path, a broken file recorded as an input failure, a batch that carries on."""
    from dexonomy_core.errors import ConfigError, UnknownNameError

    paths = write_dexgraspbench(tmp_path, cube_folder, grasps)
    (tmp_path / "graspdata" / "broken.npy").write_bytes(b"not numpy")
    report = validate(tmp_path / "graspdata", hand="allegro", friction="normal", out=tmp_path / "out")
    assert report.source == "dexgraspbench" and len(report.grasps) == 4
    expected = {"holds": True, "no_squeeze": False, "away": False}
    assert {report.paths[i]: ok for i, ok in report.verdicts().items() if i != "broken"} == {
        str(paths[name]): ok for name, ok in expected.items()
    }
    assert report.verdicts()[f"cube/{paths['holds'].parent.name}/0"] and report.successes == 1
    broken = next(g for g in report.grasps if g.id == "broken")
    assert broken.validation is not None and "cannot be read" in broken.validation.reason
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["validated"] == 4 and summary["successes"] == 1 and summary["friction"] == "normal"
    lines = (tmp_path / "out" / "validation.jsonl").read_text().splitlines()
    ids = sorted(json.loads(line)["id"] for line in lines)
    assert ids[0] == "broken" and ids[1:] == [f"cube/{paths['holds'].parent.name}/{i}" for i in range(3)]
    assert summary["failures_by_filter"]["input"] == 1 and summary["failures_by_filter"]["displacement"] >= 1
    with pytest.raises(ConfigError, match="which hand"):
        validate(tmp_path / "graspdata")
    with pytest.raises(UnknownNameError, match="dexgraspbench"):
        validate(tmp_path / "graspdata", hand="allegro", reader="dexgraspbnech")


def test_a_third_party_grasp_reader_plugin_feeds_the_core_validate(
    tmp_path, cube_folder, grasps, monkeypatch
):
    """A plugin's dexonomy_register_grasp_readers adds a file format: validate() picks it for the
    files it claims and judges them with the registered validate stage."""
    from dexonomy_core import plugins
    from dexonomy_core.hand import load_hand
    from dexonomy_core.hookspecs import hookimpl
    from dexonomy_core.validation import ReadGrasp

    joints = tuple(load_hand("allegro").joint_names)

    class JsonPoses:  # one JSON file per grasp: the object folder, scale, pose and three vectors
        force_frame = "world"

        def claims(self, paths):
            return all(p.suffix == ".json" for p in paths)

        def read(self, paths, hand):
            out = []
            for p in sorted(paths):
                d = json.loads(p.read_text())
                poses = {k: HandPose.from_qpos(np.array(d[k])) for k in ("pregrasp", "grasp", "squeeze")}
                record = RefinedGrasp(
                    id=p.stem, hand=hand, object_id=Path(d["object"]).name, object_scale=d["scale"],
                    template="", grasp_type="", T_world_obj=np.array(d["obj_pose"]), joint_names=joints,
                    **poses,
                )  # fmt: skip
                out.append(ReadGrasp(p, p.stem, record, Path(d["object"]).parent))
            return out

    class Plugin:
        @hookimpl
        def dexonomy_register_grasp_readers(self, registry):
            registry.add("json_poses", JsonPoses())

    pm = plugins.new_plugin_manager()
    pm.register(Plugin(), name="json_poses_plugin")
    regs = plugins.collect_registries(pm)
    assert regs.grasp_readers.entry("json_poses").source == "json_poses_plugin"
    monkeypatch.setattr(plugins, "registries", lambda: regs)
    files = []
    for name in ("holds", "away"):
        g = grasps[name]
        f = tmp_path / f"{name}.json"
        f.write_text(json.dumps({"object": str(cube_folder), "scale": SCALE, "obj_pose": g["obj_pose"].tolist(),
                                 **{k: g[k].tolist() for k in ("pregrasp", "grasp", "squeeze")}}))  # fmt: skip
        files.append(f)
    report = validate(files, hand="allegro")
    assert report.source == "json_poses" and report.verdicts() == {"holds": True, "away": False}


def test_cli_validates_files_and_prints_the_count(tmp_path, cube_folder, grasps, capsys):
    from dexonomy_core.cli.app import main

    paths = write_dexgraspbench(tmp_path, cube_folder, {"holds": grasps["holds"]})
    with pytest.raises(SystemExit) as exit_:
        main(["validate", str(paths["holds"]), "--hand", "allegro", "--out", str(tmp_path / "v")])
    assert exit_.value.code == 0
    assert "validated 1 grasps at normal friction: 1 succeeded" in capsys.readouterr().out
    assert json.loads((tmp_path / "v" / "summary.json").read_text())["successes"] == 1


def test_wrong_hand_for_the_files_is_an_input_failure(tmp_path, cube_folder, grasps):
    write_dexgraspbench(tmp_path, cube_folder, {"holds": grasps["holds"]})
    (judged,) = validate(tmp_path / "graspdata", hand="shadow").grasps
    failed = judged.failed_stage
    assert failed is not None and failed.filter == "input" and "needs 29" in failed.reason


@pytest.mark.slow
def test_processes_give_the_same_outcomes_as_one(cube_folder, grasps):
    jobs = [
        ValidationJob(
            name, "allegro", str(cube_folder), SCALE, g["obj_pose"], g["pregrasp"], g["grasp"], g["squeeze"]
        )
        for name, g in grasps.items()
    ] * 2
    one = validate_jobs(jobs, MujocoValidateConfig(), n_jobs=1)
    two = validate_jobs(jobs, MujocoValidateConfig(), n_jobs=2)
    for a, b in zip(one, two, strict=True):
        assert a.success == b.success and a.reason == b.reason
        np.testing.assert_array_equal(a.displacement, b.displacement)


def refined(gid, g, *, scale=SCALE, object_id="cube"):
    return refined_grasp(gid, g, scale=scale, object_id=object_id)


def test_stage_keeps_successes_and_drops_failures_with_records(cube_folder, grasps):
    import dexonomy_plugins.validate_mujoco as plugin

    from dexonomy_core.plugins import collect_registries, new_plugin_manager

    pm = new_plugin_manager()  # registered by its entry point once pyproject.toml names it
    if not pm.is_registered(plugin):
        pm.register(plugin, name="validate_mujoco")
    factory = collect_registries(pm).stages.get_stage("validate", "mujoco")
    stage = factory({"objects_dir": str(cube_folder.parent), "friction": "hard"})
    assert isinstance(stage, MujocoValidateStage)
    batch = [refined(name, g) for name, g in grasps.items()] + [
        refined("ghost", grasps["holds"], object_id="nope")
    ]
    result = stage.run(batch)
    assert [g.id for g in result.output] == ["holds"]
    kept = result.output[0]
    assert kept.success and kept.validation is not None and kept.validation.friction == "hard"
    drops = {d.id: d for d in result.drops}
    assert set(drops) == {"no_squeeze", "away", "ghost"}
    assert drops["away"].filter == "displacement" and drops["away"].record.validation.reason.startswith(
        "moved"
    )
    assert drops["ghost"].filter == "input" and "no convex pieces" in drops["ghost"].reason
    assert stage.run([]).n_out == 0


def test_stage_reorders_joints_by_name(cube_folder, grasps):
    g = grasps["holds"]
    r = refined("holds", g)
    perm = np.arange(16)[::-1]
    names = tuple(np.array(r.joint_names)[perm])

    def flip(v):
        return np.concatenate([v[:7], v[7:][perm]])

    shuffled = refined(
        "holds",
        {k: flip(v) if k != "obj_pose" else v for k, v in g.items() if k != "pieces" and k != "closing"},
    )
    shuffled = RefinedGrasp.from_dict({**shuffled.to_dict(), "joint_names": list(names)})
    stage = MujocoValidateStage({"objects_dir": str(cube_folder.parent)})
    assert stage.run([shuffled]).n_out == 1


_WORLD: dict = {}


def _conformance_world() -> dict:
    """A cube object folder and a holding grasp, built once for the conformance suite."""
    if not _WORLD:
        import atexit
        import shutil
        import tempfile
        from pathlib import Path

        from dexonomy_core.hand import load_hand

        root = Path(tempfile.mkdtemp(prefix="dexonomy-validate-"))
        atexit.register(shutil.rmtree, root, True)
        write_object_folder(root, "cube", [box_vertices(EDGE) / SCALE])
        _WORLD.update(root=root, grasp=allegro_box_grasp(load_hand("allegro"), edge=EDGE))
    return _WORLD


class TestMujocoValidateConformance(StageConformance):
    def make_stage(self, config):
        return MujocoValidateStage({**config, "objects_dir": str(_conformance_world()["root"])})

    def make_input(self):
        g = _conformance_world()["grasp"]
        return [refined("holds", g), refined("no_squeeze", {**g, "squeeze": g["grasp"]})]


def test_stage_keeps_its_worker_processes_across_batches(cube_folder, grasps):
    """A run calls the stage once per object-scale: the workers (and the hands they loaded)
    must live across those calls, give the in-process verdicts, and stop on close()."""
    batch = [refined(name, g) for name, g in grasps.items()]
    here = MujocoValidateStage({"objects_dir": str(cube_folder.parent)}).run(batch)
    stage = MujocoValidateStage({"objects_dir": str(cube_folder.parent), "jobs": 2})
    try:
        first = stage.run(batch)
        assert stage._pool is not None
        workers = set(stage._pool.executor()._processes)
        second = stage.run(batch)
        assert set(stage._pool.executor()._processes) == workers and len(workers) == 2
    finally:
        stage.close()
    assert stage._pool is None
    for result in (first, second):
        assert [g.id for g in result.output] == [g.id for g in here.output] == ["holds"]
        assert {d.id: d.reason for d in result.drops} == {d.id: d.reason for d in here.drops}


def test_validator_cache_keeps_only_the_recent_scenes(cube_folder, grasps):
    from dexonomy_plugins.validate_mujoco.batch import ValidatorCache

    g = grasps["holds"]
    cache = ValidatorCache(MujocoValidateConfig(), max_scenes=1)
    jobs = [
        ValidationJob(
            "a", "allegro", str(cube_folder), s, g["obj_pose"], g["pregrasp"], g["grasp"], g["squeeze"]
        )
        for s in (SCALE, SCALE * 1.01, SCALE)
    ]
    outcomes = [cache.run(job) for job in jobs]
    assert cache.scenes_built == 3  # the first scene was dropped for the second, then rebuilt
    assert outcomes[0].success and outcomes[2].success
    assert outcomes[0].reason == outcomes[2].reason


def test_stage_pushes_along_the_object_axes_in_any_world_frame(cube_folder, grasps):
    """The stage validates in the object's frame, as the reference does: turning the whole
    world (object and hand together) changes no displacement, while forces along the world
    axes would push the turned grasp other ways."""
    from dexonomy_core.so3 import pose_multiply

    g = grasps["holds"]
    T = np.array([0.1, 0.2, -0.3, math.cos(0.6), 0.6 * math.sin(0.6), 0.0, 0.8 * math.sin(0.6)])

    def turned(v):
        return np.concatenate([pose_multiply(T, v[:7]), v[7:]])

    g_turned = {
        "obj_pose": pose_multiply(T, g["obj_pose"]),
        **{k: turned(g[k]) for k in ("pregrasp", "grasp", "squeeze")},
    }
    full = {"stop_on_failure": False, "early_exit": False}
    stage = MujocoValidateStage({"objects_dir": str(cube_folder.parent), **full})
    ours = [stage.run([refined(name, x)]).output[0].validation for name, x in (("a", g), ("b", g_turned))]
    same_world = np.max(np.abs(ours[0].displacement - ours[1].displacement))
    np.testing.assert_allclose(ours[0].rotation, ours[1].rotation, atol=1e-3)
    jobs = [
        ValidationJob(
            n, "allegro", str(cube_folder), SCALE, x["obj_pose"], x["pregrasp"], x["grasp"], x["squeeze"]
        )
        for n, x in (("a", g), ("b", g_turned))
    ]
    world = validate_jobs(jobs, MujocoValidateConfig(**full))
    world_axes = np.max(np.abs(world[0].displacement - world[1].displacement))
    # same world: only round-off (the turned poses differ in their last bits); world axes: real
    assert same_world < 1e-7 and world_axes > 2e-5


def test_cli_names_a_missing_input_instead_of_asking_for_a_hand(tmp_path, capsys):
    from dexonomy_core.cli.app import main

    with pytest.raises(SystemExit) as exit_:
        main(["validate", str(tmp_path / "no_such_run"), "--out", str(tmp_path / "v")])
    assert exit_.value.code != 0
    err = capsys.readouterr().err
    assert "no such file or folder" in err and "no_such_run" in err and "--hand" not in err
    assert not (tmp_path / "v").exists()


def test_cli_protocol_dexgraspbench_judges_files_and_refuses_an_unknown_one(
    tmp_path, cube_folder, grasps, capsys
):
    from dexonomy_core.cli.app import main

    paths = write_dexgraspbench(tmp_path, cube_folder, {"holds": grasps["holds"], "away": grasps["away"]})
    with pytest.raises(SystemExit) as exit_:
        main(["validate", str(tmp_path / "graspdata"), "--hand", "allegro", "--protocol", "dexgraspbench",
              "--out", str(tmp_path / "v")])  # fmt: skip
    assert exit_.value.code == 0
    lines = [json.loads(x) for x in (tmp_path / "v" / "validation.jsonl").read_text().splitlines()]
    assert {Path(x["path"]): x["success"] for x in lines} == {paths["holds"]: True, paths["away"]: False}
    capsys.readouterr()
    with pytest.raises(SystemExit) as exit_:
        main(["validate", str(tmp_path / "graspdata"), "--hand", "allegro", "--protocol", "dexgrasbench",
              "--out", str(tmp_path / "w")])  # fmt: skip
    err = capsys.readouterr()
    assert exit_.value.code != 0 and "Traceback" not in err.err and "dexgraspbench" in err.err + err.out


def test_a_relative_obj_path_is_found_above_the_grasp_file(tmp_path, cube_folder, grasps, monkeypatch):
    """DexGraspBench's own files name objects relative to its checkout
    (``assets/example_object/<id>``): read from anywhere, the folder above the file is used."""
    import shutil

    checkout = tmp_path / "checkout"
    shutil.copytree(cube_folder, checkout / "assets" / "objects" / "cube")
    paths = write_dexgraspbench(checkout / "output" / "ex", checkout / "assets" / "objects" / "cube", grasps)
    for path in paths.values():
        data = np.load(path, allow_pickle=True).item()
        data["obj_path"] = "assets/objects/cube"
        np.save(path, data)
    monkeypatch.chdir(tmp_path)
    g = read_grasp_file(paths["holds"])
    assert g.obj_path == checkout / "assets" / "objects" / "cube"
    report = validate(checkout / "output" / "ex" / "graspdata", hand="allegro")
    assert {Path(report.paths[x.id]): x.success for x in report.grasps}[paths["holds"]]


def test_files_given_one_by_one_from_several_folders_keep_unique_ids(tmp_path, cube_folder, grasps):
    """`dexonomy validate graspdata/*/*/*.npy`: files of the same name in different folders."""
    a = write_dexgraspbench(tmp_path / "a", cube_folder, {"holds": grasps["holds"]})["holds"]
    b = write_dexgraspbench(tmp_path / "b", cube_folder, {"away": grasps["away"]})["away"]
    assert a.name == b.name
    report = validate([a, b], hand="allegro")
    ids = {Path(report.paths[g.id]): g.id for g in report.grasps}
    assert len(set(ids.values())) == 2 and ids[a].startswith("a/") and ids[b].startswith("b/")
    assert {ids[a]: True, ids[b]: False} == report.verdicts()
