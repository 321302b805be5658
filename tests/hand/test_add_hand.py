"""`dexonomy add-hand`: a new hand onboarded from its model alone, as a plugin package that
registers it through a real entry point (Menagerie models, real MuJoCo, real checks)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from dexonomy_core.hand import load_hand
from dexonomy_core.hand.onboard import ONBOARD_ARMATURE, rotor_inertia

pytestmark = pytest.mark.skipif(not os.environ.get("MENAGERIE_ROOT"), reason="needs an offline Menagerie")


def _cli(*args: str, cwd: Path, pythonpath: str = "") -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "COLUMNS": "250"}
    if pythonpath:
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [pythonpath, env.get("PYTHONPATH", "")]))
    return subprocess.run(
        [sys.executable, "-m", "dexonomy_core", *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=cwd,
        timeout=300,
    )


@pytest.mark.parametrize("hand", ["allegro", "shadow"])
def test_the_inferred_fingers_and_palm_are_those_of_the_shipped_descriptions(hand: str) -> None:
    from dexonomy_core.hand.onboard import infer_structure, load_model

    shipped = load_hand(hand).description
    structure = infer_structure(load_model(shipped.model.model_dump(exclude_none=True)))
    assert structure.palm == shipped.root_body == shipped.palm_links[0]
    assert structure.fingers == {f.name: list(f.links) for f in shipped.fingers}
    assert set(structure.locked_joints) == set(shipped.locked_joints)


def test_add_hand_writes_a_plugin_package_whose_hand_passes_its_checks(tmp_path: Path) -> None:
    _onboard_leap(tmp_path)


def _onboard_leap(tmp_path: Path) -> Path:
    """`add-hand leap2` into tmp_path/pkg, its checks, and the package on the path as installed."""
    out = tmp_path / "pkg"
    made = _cli("add-hand", "leap2", "--menagerie", "leap_hand", "--out", str(out), cwd=tmp_path)
    assert made.returncode == 0, made.stdout + made.stderr
    assert (
        "thumb: th_ds, th_px, th_bs, th_mp" in made.stdout
        and "leap2:" in made.stdout
        and "passed" in made.stdout
    )
    hand_yaml = out / "dexonomy_hand_leap2" / "hands" / "leap2" / "hand.yaml"
    desc = yaml.safe_load(hand_yaml.read_text())
    assert desc["name"] == "leap2" and desc["model"] == {"menagerie": "leap_hand", "entry": "right_hand"}
    # Menagerie's LEAP has no rotor inertia: without it its grasps slide off in validation.
    assert desc["joint_dynamics"] == {"armature": ONBOARD_ARMATURE}
    assert "# NOTE: the model's finger joints have (almost) no rotor inertia" in hand_yaml.read_text()
    assert {k["link"] for k in desc["keypoints"]} >= {"if_ds", "th_ds", "palm"} and desc["skeleton"]
    pyproject = (out / "pyproject.toml").read_text()
    assert '[project.entry-points.dexonomy]\nleap2 = "dexonomy_hand_leap2"' in pyproject
    # what `pip install` of the package declares: its entry point, on the path
    info = out / "dexonomy_hand_leap2-0.1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: dexonomy-hand-leap2\nVersion: 0.1.0\n")
    (info / "entry_points.txt").write_text("[dexonomy]\nleap2 = dexonomy_hand_leap2\n")
    checked = _cli("hands", "check", "leap2", cwd=tmp_path, pythonpath=str(out))
    assert checked.returncode == 0 and "leap2: " in checked.stdout, checked.stdout + checked.stderr
    starters = sorted(p.name for p in (out / "dexonomy_hand_leap2" / "templates" / "leap2").glob("*.yaml"))
    assert "fingertip.yaml" in starters, made.stdout
    checked = _cli("templates", "check", "fingertip", "--hand", "leap2", cwd=tmp_path, pythonpath=str(out))
    assert checked.returncode == 0, checked.stdout + checked.stderr  # its template folder is registered
    return out


@pytest.mark.slow
def test_a_new_hand_synthesises_at_once_with_its_starter_templates(
    tmp_path: Path, demo_objects: Path
) -> None:
    out = _onboard_leap(tmp_path)
    run = tmp_path / "run"
    args = [
        "synth",
        "--hand",
        "leap2",
        "--type",
        "fingertip",
        "--objects",
        str(demo_objects),
        "--scales",
        "0.04,0.06",
    ]
    proc = _cli(
        *args,
        "--attempts",
        "4",
        "--epochs",
        "2",
        "--jobs",
        "1",
        "--log",
        "",
        "--out",
        str(run),
        cwd=tmp_path,
        pythonpath=str(out),
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    import json

    summary = json.loads((run / "summary.json").read_text())
    assert summary["hand"] == "leap2" and summary["attempts"] > 0, (
        "the starter templates give alignment candidates"
    )
    # Measured: 19 of 20 (1 of 17 before add-hand gave the model rotor inertia).
    assert summary["successes"] >= summary["attempts"] // 2, summary


def test_rotor_inertia_is_added_only_where_the_model_has_none(tmp_path: Path) -> None:
    # Shadow's Menagerie joints carry armature 2e-4; Allegro's carry none (the shipped
    # description adds it, by this very rule: without its joint_dynamics the model has none).
    assert rotor_inertia(load_hand("shadow")) == (None, None)
    assert rotor_inertia(load_hand("allegro")) == (None, None)
    data = yaml.safe_load(load_hand("allegro").yaml_path.read_text())
    assert data.pop("joint_dynamics") == {"armature": ONBOARD_ARMATURE}
    (tmp_path / "hand.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    dynamics, note = rotor_inertia(load_hand(tmp_path / "hand.yaml"))
    assert dynamics == {"armature": ONBOARD_ARMATURE} and note and "armature 0 kg m2" in note


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["Leap"], "is not a lower-case identifier"),
        (["leap3"], "give the model: --menagerie ROBOT or --model FILE"),
        (["leap3", "--menagerie", "leap_hand", "--model", "x.xml"], "give the model"),
        (
            ["leap3", "--menagerie", "leap_hand", "--palm", "plam"],
            "unknown body 'plam' — did you mean 'palm'",
        ),
    ],
)
def test_add_hand_says_what_is_wrong(tmp_path: Path, args: list[str], message: str) -> None:
    proc = _cli("add-hand", *args, cwd=tmp_path)
    assert proc.returncode == 2 and message in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert not list(tmp_path.iterdir()), "nothing is written before the inputs are known to be good"
