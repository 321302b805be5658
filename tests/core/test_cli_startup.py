"""`dexonomy --help` stays instant: building the CLI imports no heavy library."""

from __future__ import annotations

import subprocess
import sys

HEAVY = ("mujoco", "warp", "pinocchio", "coal", "trimesh", "coacd", "mink", "mcap", "scipy", "numpy")


def test_help_imports_no_heavy_module() -> None:
    code = (
        "import sys\n"
        "from dexonomy_core.cli.app import build_app\n"
        "build_app()\n"
        f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"heavy modules imported at CLI start-up: {out.stdout.strip()}"


def test_help_lists_core_commands() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "--help"], capture_output=True, text=True, check=True
    )
    assert "plugins" in out.stdout


def test_version() -> None:
    from dexonomy_core import __version__

    out = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "--version"], capture_output=True, text=True, check=True
    )
    assert out.stdout.strip() == f"dexonomy {__version__}"
