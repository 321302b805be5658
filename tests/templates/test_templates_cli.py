"""`dexonomy templates new/edit/check/list/show` end to end (subprocess: the real console script path)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "COLUMNS": "250"}
    return subprocess.run(
        [sys.executable, "-m", "dexonomy_core", *args], capture_output=True, text=True, env=env
    )


def _new_fingertip(*args: str) -> subprocess.CompletedProcess[str]:
    return _run("templates", "new", "--hand", "allegro", "--type", "fingertip", *args)


def test_new_places_contacts_and_the_result_loads(tmp_path: Path) -> None:
    wide = yaml.safe_load(
        Path(__file__)
        .resolve()
        .parents[2]
        .joinpath("taxonomy/templates/allegro/fingertip_wide.yaml")
        .read_text()
    )
    qpos = tmp_path / "q.yaml"
    qpos.write_text(yaml.safe_dump(wide["joints"]))
    out = tmp_path / "fingertip_mine.yaml"
    proc = _new_fingertip(
        "--qpos",
        str(qpos),
        "--contacts",
        "ff_tip,mf_tip,rf_tip,th_tip",
        "--towards",
        "0.10,0,0.01",
        "--out",
        str(out),
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    made = yaml.safe_load(out.read_text())
    assert [c["link"] for c in made["contacts"]] == ["ff_tip", "mf_tip", "rf_tip", "th_tip"]
    for a, b in zip(made["contacts"], wide["contacts"], strict=True):
        assert max(abs(x - y) for x, y in zip(a["point"], b["point"], strict=True)) < 2e-4


def test_check_list_show() -> None:
    assert _run("templates", "check", "--hand", "allegro").returncode == 0
    listing = _run("templates", "list", "--hand", "shadow")
    assert listing.returncode == 0 and "1_large_diameter" in listing.stdout
    show = _run("templates", "show", "fingertip_wide", "--hand", "allegro")
    assert show.returncode == 0 and "th_tip" in show.stdout


def test_check_and_show_take_a_template_file(tmp_path: Path) -> None:
    """An author checks the file being written, not only library names; the hand is the file's."""
    data = _wide()
    mine = tmp_path / "fingertip_mine.yaml"
    mine.write_text(yaml.safe_dump(data))
    check = _run("templates", "check", str(mine))
    assert check.returncode == 0 and "allegro/fingertip_mine: ok" in check.stdout, check.stdout + check.stderr
    show = _run("templates", "show", str(mine))
    assert show.returncode == 0 and "fingertip_mine" in show.stdout and "th_tip" in show.stdout
    data["joints"]["ffj1"] = 3.0  # beyond its limit
    mine.write_text(yaml.safe_dump(data))
    bad = _run("templates", "check", str(mine))
    assert bad.returncode == 1 and "FAIL" in bad.stdout
    wrong_hand = _run("templates", "check", str(mine), "--hand", "shadow")
    assert wrong_hand.returncode != 0 and "is a template of allegro, not shadow" in wrong_hand.stderr
    missing = _run("templates", "check", str(tmp_path / "fingertip_none.yaml"))
    assert missing.returncode != 0 and "no template file" in missing.stderr


def _wide() -> dict:
    return yaml.safe_load(
        Path(__file__)
        .resolve()
        .parents[2]
        .joinpath("taxonomy/templates/allegro/fingertip_wide.yaml")
        .read_text()
    )


def _keypoint_root(joints: dict, name: str):  # type: ignore[no-untyped-def]
    import numpy as np

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates.geometry import link_frames_root

    hand = load_hand("allegro")
    kp = {k.name: k for k in hand.description.keypoints}[name]
    R, p = link_frames_root(hand, joints)[kp.link]
    return R @ np.asarray(kp.point) + p


def test_new_takes_explicit_points_and_shapes_the_thumb_by_ik(tmp_path: Path) -> None:
    import numpy as np

    wide = _wide()
    ff, th = wide["contacts"][0], wide["contacts"][3]
    target = _keypoint_root(wide["joints"], "th_tip_pad")
    start = {k: v for k, v in wide["joints"].items() if not k.startswith("th")}  # the thumb elsewhere
    out = tmp_path / "fingertip_ik.yaml"
    proc = _new_fingertip(
        "--qpos",
        ",".join(f"{k}={v}" for k, v in start.items()),
        "--ik",
        "th_tip_pad=" + ",".join(f"{x:.6f}" for x in target),
        "--contacts",
        # a point alone takes the surface normal there; a point and a normal keep both
        "ff_tip@{},{},{},mf_tip,rf_tip:rf_tip_pad,th_tip@{},{},{}/0,1,0".format(*ff["point"], *th["point"]),
        "--towards",
        "0.10,0,0.01",
        "--out",
        str(out),
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "IK: th_tip_pad within" in proc.stdout
    made = yaml.safe_load(out.read_text())
    assert np.linalg.norm(_keypoint_root(made["joints"], "th_tip_pad") - target) < 2e-3
    assert made["joints"]["ffj1"] == start["ffj1"]  # the IK moved what it had to: the thumb
    c = {x["link"]: x for x in made["contacts"]}
    np.testing.assert_allclose(c["ff_tip"]["point"], ff["point"], atol=1e-6)
    np.testing.assert_allclose(c["ff_tip"]["normal"], ff["normal"], atol=2e-3)  # the pad normal there
    np.testing.assert_allclose(c["th_tip"]["normal"], [0, 1, 0], atol=1e-6)


def test_edit_changes_joints_and_contacts_and_keeps_the_rest(tmp_path: Path) -> None:
    import math

    from dexonomy_core.templates import load_template

    path = tmp_path / "fingertip_edit.yaml"
    wide = _wide()
    wide["n_evo"], wide["parent"] = 2, "fingertip_wide~e1"  # as an evolved template
    path.write_text(yaml.safe_dump(wide))
    proc = _run(
        "templates",
        "edit",
        str(path),
        "--qpos",
        "thj3=40",
        "--degrees",
        "--drop-contacts",
        "rf_tip",
        "--add-contacts",
        "rf_tip:rf_tip_pad",
        "--notes",
        "thumb tip at 40 degrees",
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    edited = yaml.safe_load(path.read_text())
    assert math.isclose(edited["joints"]["thj3"], math.radians(40), abs_tol=1e-6)
    assert edited["joints"]["ffj1"] == wide["joints"]["ffj1"] and edited["n_evo"] == 2
    assert edited["parent"] == "fingertip_wide~e1"
    assert [c["link"] for c in edited["contacts"]] == ["ff_tip", "mf_tip", "th_tip", "rf_tip"]
    assert edited["contacts"][0] == wide["contacts"][0]  # kept contacts stay on their links
    assert edited["notes"] == "thumb tip at 40 degrees"
    assert load_template(path).grasp_type == "fingertip"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--contacts", "ff_tipp"], "unknown link 'ff_tipp' — did you mean 'ff_tip'?"),
        (["--contacts", "ff_tip@0.1,0"], "cannot read 'ff_tip@0.1,0'"),
        (["--contacts", "ff_tip@0.1,0,0"], "88.4 mm from the surface of ff_tip"),
        (["--contacts", "ff_tip", "--ik", "th_tip_pad=0.5,0,0"], "could not reach every target: th_tip_pad"),
        (["--contacts", "ff_tip", "--ik", "th_tip_padd=0.1,0,0"], "unknown keypoint or link 'th_tip_padd'"),
        (["--contacts", "ff_tip", "--ik", "th_tip_pad=0.1,0"], "IK target th_tip_pad: '0.1,0' is not x,y,z"),
    ],
)
def test_new_says_what_is_wrong_with_its_input(tmp_path: Path, args: list[str], message: str) -> None:
    out = tmp_path / "fingertip_bad.yaml"
    proc = _new_fingertip(
        "--qpos",
        "ffj1=0.5",
        "--out",
        str(out),
        *args,
    )
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert message in proc.stderr and "Traceback" not in proc.stderr
    assert not out.exists()


def test_edit_places_new_pad_contacts_facing_the_files_object_centre(tmp_path: Path) -> None:
    import numpy as np

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import place_contact_on_pad

    wide = _wide()
    centre = [0.12, 0.03, 0.04]
    wide["object_centre"] = centre
    path = tmp_path / "fingertip_centred.yaml"
    path.write_text(yaml.safe_dump(wide))
    proc = _run("templates", "edit", str(path), "--drop-contacts", "rf_tip", "--add-contacts", "rf_tip")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rf = yaml.safe_load(path.read_text())["contacts"][-1]
    hand = load_hand("allegro")
    facing, _ = place_contact_on_pad(hand, wide["joints"], "rf_tip", np.asarray(centre))
    default, _ = place_contact_on_pad(hand, wide["joints"], "rf_tip")
    np.testing.assert_allclose(rf["point"], facing, atol=1e-6)
    assert np.linalg.norm(np.subtract(facing, default)) > 1e-3  # the centre made a difference


def test_new_refuses_a_misnamed_file_and_angles_in_degrees_without_the_flag(tmp_path: Path) -> None:
    misnamed = tmp_path / "my_grasp.yaml"
    proc = _new_fingertip("--qpos", "ffj1=0.5", "--contacts", "ff_tip,th_tip", "--out", str(misnamed))
    assert proc.returncode == 2 and "a fingertip template file is named fingertip.yaml" in proc.stderr
    assert not misnamed.exists()
    out = tmp_path / "fingertip_mine.yaml"
    proc = _new_fingertip("--qpos", "ffj1=40", "--contacts", "ff_tip,th_tip", "--out", str(out))
    assert (
        proc.returncode == 2
        and "40 rad is more than a full turn" in proc.stderr
        and "--degrees" in proc.stderr
    )
    assert not out.exists()
