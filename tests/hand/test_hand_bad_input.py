"""Broken hand descriptions: one line naming the file, the field and what to do."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from dexonomy_core.errors import HandDescriptionError
from dexonomy_core.hand import load_hand
from dexonomy_core.paths import bundled_dir

ALLEGRO = bundled_dir("hands") / "allegro" / "hand.yaml"

BROKEN_MJCF = """<mujoco>
  <worldbody>
    <body name="palm"><geom type="box" size="0.01 0.01"/></body>
  </worldbody>
</mujoco>
"""


def _allegro() -> dict[str, Any]:
    return yaml.safe_load(ALLEGRO.read_text())


def _unknown_key(d: dict[str, Any], tmp: Path) -> None:
    d["palm_normals"] = d.pop("palm_normal")


def _missing_field(d: dict[str, Any], tmp: Path) -> None:
    del d["root_body"]


def _misspelled_link(d: dict[str, Any], tmp: Path) -> None:
    d["fingers"][0]["links"][1] = "ff_distl"


def _misspelled_tip_link(d: dict[str, Any], tmp: Path) -> None:
    d["fingers"][0]["links"][0] = "ff_tpi"  # the finger's tip_link stays ff_tip


def _misspelled_menagerie(d: dict[str, Any], tmp: Path) -> None:
    d["model"]["menagerie"] = "wonik_alegro"


def _missing_joint(d: dict[str, Any], tmp: Path) -> None:
    d["locked_joints"] = ["ffj9"]


def _missing_mjcf(d: dict[str, Any], tmp: Path) -> None:
    d["model"] = {"file": "no_such_model.xml"}


def _broken_mjcf(d: dict[str, Any], tmp: Path) -> None:
    (tmp / "broken.xml").write_text(BROKEN_MJCF)
    d["model"] = {"file": "broken.xml"}


def _misspelled_actuator(d: dict[str, Any], tmp: Path) -> None:
    d["actuators"] = {"remove": ["ff_a0"]}


# case -> (mutation, substrings the one-line message must contain)
CASES = {
    "unknown key": (_unknown_key, ["unknown key 'palm_normals'", "did you mean 'palm_normal'"]),
    "missing field": (_missing_field, ["missing field 'root_body'", "add it"]),
    "misspelled link": (_misspelled_link, ["fingers[0].links[1]", "'ff_distl'", "did you mean 'ff_distal'"]),
    "misspelled tip link": (
        _misspelled_tip_link,
        ["tip_link 'ff_tip'", "the links have 'ff_tpi': fix whichever of the two is misspelled"],
    ),
    "missing joint": (_missing_joint, ["locked_joints[0]", "'ffj9'", "valid joints: ffj0"]),
    "misspelled actuator": (
        _misspelled_actuator,
        ["actuators.remove", "no actuator 'ff_a0'", "did you mean 'ffa0'"],
    ),
    "missing MJCF": (
        _missing_mjcf,
        ["field 'model'", "no_such_model.xml", "does not exist", "fix model.file"],
    ),
    "MJCF does not compile": (
        _broken_mjcf,
        ["field 'model'", "broken.xml", "does not compile in MuJoCo", "size 2 must be positive"],
    ),
}


def _write(tmp_path: Path, case: str) -> Path:
    mutate, _ = CASES[case]
    d = _allegro()
    mutate(d, tmp_path)
    path = tmp_path / "hand.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    return path


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_description_one_line(case: str, tmp_path: Path) -> None:
    path = _write(tmp_path, case)
    with pytest.raises(HandDescriptionError) as info:
        load_hand(path)
    message = str(info.value)
    assert "\n" not in message
    assert str(path) in message, message
    assert " — " in message, "the message must say what to do"
    for part in CASES[case][1]:
        assert part in message, message


def test_a_misspelled_menagerie_robot_names_the_file_and_the_robot(tmp_path: Path) -> None:
    from dexonomy_core.errors import AssetError

    d = _allegro()
    _misspelled_menagerie(d, tmp_path)
    path = tmp_path / "hand.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    with pytest.raises(AssetError) as info:
        load_hand(path)
    message = str(info.value)
    assert str(path) in message and "field 'model'" in message and "wonik_allegro" in message, message


def test_yaml_syntax_error(tmp_path: Path) -> None:
    path = tmp_path / "hand.yaml"
    path.write_text("schema_version: 1\nname: [unclosed\nroot_body: palm\n")
    with pytest.raises(HandDescriptionError) as info:
        load_hand(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    assert "YAML syntax error" in message and "line " in message and "fix the YAML" in message


def test_cli_prints_one_line_without_traceback(tmp_path: Path) -> None:
    """Through the real console script: one line, exit 2; a traceback only with DEXONOMY_DEBUG=1."""
    path = _write(tmp_path, "misspelled link")
    env = dict(os.environ, DEXONOMY_DEBUG="0")
    cmd = [sys.executable, "-m", "dexonomy_core", "hands", "check", str(path)]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr and "ff_distl" in lines[0] and str(path) in lines[0]
    env["DEXONOMY_DEBUG"] = "1"
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode != 0 and "Traceback" in proc.stderr
