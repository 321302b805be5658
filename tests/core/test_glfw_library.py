"""The CLI names pyGLFW's bundled library, so importing MuJoCo starts no version-check child
(a command killed during that import left the child printing a BrokenPipeError traceback)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

COUNT_CHILDREN = """
import subprocess, sys
started = []
real = subprocess.Popen
class Counting(real):
    def __init__(self, args, *a, **k):
        started.append(args)
        super().__init__(args, *a, **k)
subprocess.Popen = Counting
if sys.argv[1] == "cli":
    from dexonomy_core.cli.app import name_glfw_library
    name_glfw_library()
import mujoco
print(sum(1 for a in started if isinstance(a, list) and a[:1] == [sys.executable]))
"""


@pytest.mark.skipif(sys.platform != "linux", reason="pyGLFW's version check runs on Linux")
def test_importing_mujoco_from_the_cli_starts_no_python_child() -> None:
    pytest.importorskip("glfw")
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYGLFW_LIBRARY")}

    def children(mode: str) -> int:
        out = subprocess.run(
            [sys.executable, "-c", COUNT_CHILDREN, mode], env=env, capture_output=True, text=True
        )
        assert out.returncode == 0, out.stderr
        return int(out.stdout.strip().splitlines()[-1])

    assert children("plain") >= 1  # what pyGLFW does on its own
    assert children("cli") == 0


def test_a_users_own_choice_is_kept(monkeypatch: pytest.MonkeyPatch) -> None:
    from dexonomy_core.cli.app import name_glfw_library

    monkeypatch.setenv("MUJOCO_GL", "egl")
    monkeypatch.delenv("PYGLFW_LIBRARY", raising=False)
    name_glfw_library()
    assert "PYGLFW_LIBRARY" not in os.environ
    monkeypatch.setenv("MUJOCO_GL", "")
    monkeypatch.setenv("PYGLFW_LIBRARY", "/opt/mine/libglfw.so")
    name_glfw_library()
    assert os.environ["PYGLFW_LIBRARY"] == "/opt/mine/libglfw.so"
