"""dexonomy_register_commands: a third-party distribution adds a CLI sub-command."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path


def test_plugin_commands_appear_in_the_cli(tmp_path: Path) -> None:
    """dexonomy_register_commands: a third-party distribution adds a sub-command."""
    info = tmp_path / "hello_plugin-0.0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: hello-plugin\nVersion: 0.0.1\n")
    (info / "entry_points.txt").write_text("[dexonomy]\nhello = hello_plugin_mod\n")
    (tmp_path / "hello_plugin_mod.py").write_text(
        textwrap.dedent(
            """
            from dexonomy_core.hookspecs import hookimpl

            @hookimpl
            def dexonomy_register_commands(app):
                @app.command("hello")
                def hello(name: str = "world") -> None:
                    '''Say hello (added by a plugin).'''
                    print(f"hello {name}")
            """
        )
    )
    env = {"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"}
    out = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "hello", "--name", "grasp"],
        env=env,
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "hello grasp"
    listing = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "plugins"], env=env, capture_output=True, text=True
    )
    assert "hello" in listing.stdout and "hello-plugin" in listing.stdout
