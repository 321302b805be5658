"""`dexonomy build`: plans, units, the local and ray executors on real hands and meshes,
resume, failures recorded, worker deaths retried."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from dexonomy_core.build import (
    BuildPlan,
    ExecutorOptions,
    build,
    expand_units,
    iter_grasps,
    load_plan,
    summarise_build,
)
from dexonomy_core.dataset import load_run, summarise_run
from dexonomy_core.errors import ConfigError
from dexonomy_core.plugins import registries

PLAN = {"hands": ["allegro"], "types": ["fingertip"], "scales": [0.04], "attempts": 3, "seeds": [0, 1]}
"""A small plan on the demo objects (their folder is added)."""


def _plan(objects: Path, **over: object) -> BuildPlan:
    return BuildPlan.model_validate({**PLAN, "objects": [str(objects)], **over})


def _plan_file(tmp_path: Path, objects: Path, **over: object) -> tuple[dict, Path]:
    """The plan of :func:`_plan` as a YAML file for the CLI: (its data, its path)."""
    data = {**PLAN, "objects": [str(objects)], **over}
    path = tmp_path / "plan.yaml"
    path.write_text(yaml.safe_dump(data))
    return data, path


def _build_cli(plan_file: Path, out: Path, *options: str) -> list[str]:
    return [sys.executable, "-m", "dexonomy_core", "build", str(plan_file), "--out", str(out), *options]


def _grasps(dataset: Path) -> list[tuple[str, bool, tuple[float, ...] | None]]:
    return sorted(
        (g.id, g.object_id, g.success, None if g.grasp is None else tuple(np.round(g.grasp.qpos, 9)))
        for g in iter_grasps(dataset)
    )


def test_a_plan_expands_into_one_unit_per_hand_type_object_scale_friction_seed(demo_objects: Path) -> None:
    plan = _plan(demo_objects, scales=[0.04, 0.05], frictions=["normal", "hard"])
    units = expand_units(plan)
    assert len(units) == 1 * 1 * 2 * 2 * 2 * 2  # hand x type x objects x scales x frictions x seeds
    assert len({u.key for u in units}) == len(units)
    assert {u.object_id for u in units} == {"sphere", "cylinder"}


@pytest.mark.parametrize(
    ("change", "says"),
    [
        ({"scales": [-1]}, "scales"),
        ({"types": {"shadow": ["11"]}}, "no entry for hand 'allegro'"),
        ({"attempts": 0}, "attempts"),
        ({"synth": {"seed": 3}}, "keys of the plan itself"),
        ({"colour": "red"}, "colour"),
    ],
)
def test_a_bad_plan_is_one_clear_error(tmp_path: Path, demo_objects: Path, change: dict, says: str) -> None:
    _, path = _plan_file(tmp_path, demo_objects, **change)
    with pytest.raises(ConfigError, match=says):
        plan, _ = load_plan(path)
        expand_units(plan)


def test_the_cli_builds_resumes_and_refuses_another_plan(tmp_path: Path, demo_objects: Path) -> None:
    plan, plan_file = _plan_file(tmp_path, demo_objects, seeds=[0])
    out = tmp_path / "ds"
    cmd = _build_cli(plan_file, out, "--jobs", "2")
    first = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["units_finished"] == summary["units_planned"] == 2
    units = [json.loads(line) for line in (out / "units.jsonl").read_text().splitlines()]
    assert summary["attempts"] == sum(u["result"]["attempts"] for u in units)
    assert summary["successes"] == sum(u["result"]["successes"] for u in units) > 0
    # read one run's columns at a time, the build's summary is that of all its grasp records
    records = summarise_run(list(iter_grasps(out)))
    for key in (
        "attempts",
        "successes",
        "gsr",
        "cln_mean",
        "cdc_median_mm",
        "pd_max_mm",
        "spd_max_mm",
        "diversity",
    ):
        assert summary[key] == pytest.approx(records[key]), key
    assert {k: (v["attempts"], v["successes"]) for k, v in summary["per_type"].items()} == {
        k: (v["attempts"], v["successes"]) for k, v in records["per_type"].items()
    }
    assert summary["per_hand_type"]["allegro/fingertip"]["attempts"] == summary["attempts"]
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["partitions"] == {"allegro/fingertip": list(range(len(manifest["units"])))}
    assert sum(u["rows"] for u in manifest["units"]) == summary["attempts"]
    for u in manifest["units"]:
        assert u["shards"] and all((out / s).is_file() for s in u["shards"])
        assert len(load_run(out / u["run"]).grasps()) == u["rows"]
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0 and len((out / "units.jsonl").read_text().splitlines()) == 2, (
        "nothing re-run"
    )
    stats = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "stats", str(out), "--json"], capture_output=True, text=True
    )
    assert json.loads(stats.stdout)["successes"] == summary["successes"]
    plan_file.write_text(yaml.safe_dump({**plan, "attempts": 4}))
    other = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert other.returncode != 0 and "another plan" in other.stderr and "Traceback" not in other.stderr


def test_a_failing_unit_is_recorded_and_the_build_goes_on(tmp_path: Path, demo_objects: Path) -> None:
    plan = _plan(demo_objects, types=["fingertip", "19"], seeds=[0])  # allegro has no type-19 template
    summary = build(plan, tmp_path / "ds", options=ExecutorOptions(jobs=2))
    lines = [json.loads(line) for line in (tmp_path / "ds" / "units.jsonl").read_text().splitlines()]
    failed = [r for r in lines if r["error"]]
    assert len(lines) == 4 and len(failed) == 2
    assert all("no template" in r["error"] for r in failed)
    assert summary["units_finished"] == 2 and summary["units_planned"] == 4


def test_ray_and_local_give_the_same_grasps(tmp_path: Path, demo_objects: Path) -> None:
    pytest.importorskip("ray")
    plan = _plan(demo_objects)
    local = build(plan, tmp_path / "local", options=ExecutorOptions(jobs=1))
    ray = build(plan, tmp_path / "ray", executor="ray", options=ExecutorOptions(jobs=2))
    assert _grasps(tmp_path / "local") == _grasps(tmp_path / "ray")
    assert local["successes"] == ray["successes"] > 0
    assert summarise_build(tmp_path / "ray")["attempts"] == ray["attempts"]


@pytest.mark.parametrize("executor", ["local", "ray"])
def test_a_unit_whose_worker_dies_is_run_again_and_a_units_error_is_reported(
    tmp_path: Path, executor: str
) -> None:
    import unit_work

    if executor == "ray":
        cloudpickle = pytest.importorskip("ray.cloudpickle")
        cloudpickle.register_pickle_by_value(unit_work)  # Ray's workers do not see tests/

    runner = registries().executors.get(executor)(ExecutorOptions(jobs=2, retries=2))
    units = [{"object_id": f"o{i}"} for i in range(3)]
    try:
        done = list(runner.run(unit_work.dies_once, units, str(tmp_path)))
        assert sorted(o.result["key"] for o in done if o.result) == ["o0", "o1", "o2"]
        assert not any(o.error for o in done), "each unit once, none lost, none twice"
        errors = list(runner.run(unit_work.fails, units[:1], str(tmp_path)))
        assert len(errors) == 1 and "ValueError: bad unit o0" in errors[0].error
    finally:
        runner.close()


def test_a_third_party_executor_plugs_in_through_its_hook(tmp_path: Path, demo_objects: Path) -> None:
    from dexonomy_core import plugins
    from dexonomy_core.build import UnitOutcome
    from dexonomy_core.hookspecs import hookimpl

    ran: list[str] = []

    class InDriver:  # runs every unit in the driver process, in plan order
        def __init__(self, options: ExecutorOptions) -> None:
            self.options = options

        def run(self, work, units, dataset_dir):  # type: ignore[no-untyped-def]
            for u in units:
                ran.append(u["object_id"])
                yield UnitOutcome(u, result=work(u, dataset_dir))

        def close(self) -> None:
            pass

    class Plugin:
        @hookimpl
        def dexonomy_register_executors(self, registry):  # type: ignore[no-untyped-def]
            registry.add("in_driver", InDriver)

    pm = plugins.new_plugin_manager()
    pm.register(Plugin(), name="in_driver_plugin")
    regs = plugins.collect_registries(pm)
    summary = build(_plan(demo_objects, seeds=[0]), tmp_path / "ds", executor="in_driver", registries=regs)
    assert sorted(ran) == ["cylinder", "sphere"]
    assert summary["units_finished"] == 2 and summary["attempts"] > 0
    with pytest.raises(Exception, match="in_driver"):
        build(_plan(demo_objects, seeds=[0]), tmp_path / "other", executor="in_drivr", registries=regs)


def test_a_killed_build_resumes_to_the_grasps_of_an_undisturbed_one(
    tmp_path: Path, demo_objects: Path
) -> None:
    import os
    import signal
    import time

    plan, plan_file = _plan_file(tmp_path, demo_objects, scales=[0.04, 0.05])
    reference = build(BuildPlan.model_validate(plan), tmp_path / "reference", options=ExecutorOptions(jobs=2))
    out = tmp_path / "killed"
    cmd = _build_cli(plan_file, out, "--jobs", "2")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    log = out / "units.jsonl"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and not (log.is_file() and log.read_text().count("\n") >= 2):
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the driver and its workers, mid-build
    proc.wait()
    killed_at = log.read_text().count("\n") if log.is_file() else 0
    assert 0 < killed_at < 8, "killed mid-build"
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr
    from dexonomy_core.build import finished_units

    lines = [
        json.loads(line) for line in log.read_text().splitlines() if line.endswith("}")
    ]  # not a torn one
    assert set(finished_units(out)) == {r["key"] for r in lines if r["result"]}
    assert len({r["key"] for r in lines}) == len(lines) == 8, "every unit once"
    assert _grasps(out) == _grasps(tmp_path / "reference")
    assert json.loads((out / "summary.json").read_text())["successes"] == reference["successes"]


def _start_ray_node(args: list[str], log: Path) -> subprocess.Popen:
    """One Ray node in a process group of its own (``ray start --block``), so that killing the
    group kills the node: its raylet, its workers and its agents."""
    import os

    ray = Path(sys.executable).with_name("ray")
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    with open(log, "w") as out:
        return subprocess.Popen(
            [str(ray), "start", "--block", "--num-cpus=1", *args], stdout=out, stderr=subprocess.STDOUT,
            start_new_session=True, env=env,
        )  # fmt: skip


def test_a_two_node_ray_cluster_loses_a_node_and_the_build_loses_nothing(
    tmp_path: Path, demo_objects: Path
) -> None:
    import os
    import signal
    import socket
    import tempfile
    import time

    pytest.importorskip("ray")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    ray_tmp = Path(tempfile.mkdtemp(prefix="rt"))  # Ray's socket paths must stay short
    head = _start_ray_node(
        [
            "--head",
            f"--port={port}",
            "--include-dashboard=false",
            f"--temp-dir={ray_tmp}",
            "--disable-usage-stats",
        ],
        tmp_path / "head.log",
    )
    nodes = [head]
    try:
        time.sleep(5)
        nodes.append(_start_ray_node([f"--address=127.0.0.1:{port}"], tmp_path / "node.log"))
        time.sleep(5)
        plan, plan_file = _plan_file(tmp_path, demo_objects, scales=[0.04, 0.05])
        reference = build(
            BuildPlan.model_validate(plan), tmp_path / "reference", options=ExecutorOptions(jobs=2)
        )
        out = tmp_path / "cluster"
        driver = subprocess.Popen(
            _build_cli(plan_file, out, "--executor", "ray", "--ray-address", f"127.0.0.1:{port}"),
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )  # fmt: skip
        log = out / "units.jsonl"
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and not (log.is_file() and log.read_text().count("\n") >= 1):
            time.sleep(0.05)
        os.killpg(nodes[1].pid, signal.SIGKILL)  # the second node dies mid-build
        nodes[1].wait()
        _stdout, stderr = driver.communicate(timeout=600)
        assert driver.returncode == 0, stderr
        lines = [json.loads(line) for line in log.read_text().splitlines()]
        assert len(lines) == 8 and len({r["key"] for r in lines}) == 8, "every unit once"
        assert not any(r["error"] for r in lines), "none lost"
        assert _grasps(out) == _grasps(tmp_path / "reference")
        assert json.loads((out / "summary.json").read_text())["successes"] == reference["successes"]
    finally:
        for node in nodes:
            if node.poll() is None:
                os.killpg(node.pid, signal.SIGKILL)
                node.wait()
        import shutil

        shutil.rmtree(ray_tmp, ignore_errors=True)
