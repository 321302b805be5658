"""The built wheel carries hands/, taxonomy/ and plugins/ and works outside the source tree."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(out),
            str(REPO),
        ],
        check=True,
        capture_output=True,
    )
    (whl,) = out.glob("dexonomy-*.whl")
    return whl


def test_wheel_contains_the_top_level_data(wheel: Path) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    assert any(n.startswith("dexonomy_plugins/hands_builtin/") for n in names)
    assert any(n.startswith("dexonomy_core/bundled/hands/") and n.endswith("hand.yaml") for n in names)
    assert any(n.startswith("dexonomy_core/bundled/taxonomy/") and n.endswith(".yaml") for n in names)
    assert not any(n.startswith(("tests/", "tools/")) for n in names)


def test_wheel_installs_into_a_fresh_venv_and_lists_hands(wheel: Path, tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--no-deps", "--no-index", str(wheel)], check=True)
    # Dependencies (mujoco, pydantic, ...) come from this interpreter's site-packages, added
    # *after* the fresh venv's own, so the wheel's copy of dexonomy wins over the editable one.
    site = subprocess.run(
        [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    Path(site, "zz_host_site.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    run = subprocess.run(
        [str(venv / "bin" / "dexonomy"), "hands", "list"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    for hand in ("shadow", "allegro", "inspire"):
        assert hand in run.stdout
    where = subprocess.run(
        [
            str(py),
            "-c",
            "import dexonomy_core, dexonomy_plugins; print(dexonomy_core.__file__, dexonomy_plugins.__file__)",
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
    ).stdout
    assert str(venv) in where and str(REPO) not in where, where
