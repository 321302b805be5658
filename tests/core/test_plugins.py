"""The plugin system: built-ins load through entry points, misspelled hooks are rejected,
plugins can be disabled, registries reject duplicates and list valid names."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from dexonomy_core import hookspecs, plugins
from dexonomy_core.errors import PluginError, UnknownNameError
from dexonomy_core.registries import HandRegistry, Registry, StageRegistry

BUILTINS = {"hands_builtin", "taxonomy_grasp", "log_mcap"}


def test_builtin_plugins_load_through_entry_points() -> None:
    pm = plugins.new_plugin_manager()
    infos = {i.name: i for i in plugins.plugin_infos(pm)}
    assert set(infos) >= BUILTINS
    for name in BUILTINS:
        assert infos[name].distribution == "dexonomy", "built-ins come from the dexonomy distribution"
        assert infos[name].module.startswith("dexonomy_plugins.")


def test_misspelled_hook_is_rejected() -> None:
    class Typo:
        @hookspecs.hookimpl
        def dexonomy_register_hand(self, registry):  # missing 's'
            pass

    pm = plugins.new_plugin_manager(load_entry_points=False)
    pm.register(Typo(), name="typo")
    with pytest.raises(
        PluginError,
        match="plugin 'typo': unknown hook 'dexonomy_register_hand' — did you mean 'dexonomy_register_hands'",
    ):
        plugins.check_pending(pm)


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (  # pluggy would ignore it: the plugin would silently do nothing
            "def dexonomy_register_sinks(registry):\n    pass\n",
            "plugin 'nohook': dexonomy_register_sinks is not decorated with @hookimpl",
        ),
        (
            "@hookimpl\ndef dexonomy_register_hands(reg):\n    pass\n",
            "plugin 'nohook': Argument(s) {'reg'} are declared in the hookimpl but can not be found in the hookspec",
        ),
    ],
)
def test_an_undecorated_hook_or_wrong_arguments_fail_in_one_line(
    tmp_path: Path, body: str, message: str
) -> None:
    _write_dist(tmp_path, "nohook", "nohook_mod", "from dexonomy_core.hookspecs import hookimpl\n\n" + body)
    env = {**_clean_env(), "PYTHONPATH": str(tmp_path), "COLUMNS": "300"}
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "plugins"], env=env, capture_output=True, text=True
    )
    assert proc.returncode == 2, proc.stdout
    assert message in proc.stderr and "Traceback" not in proc.stderr, proc.stderr


def test_hook_implementation_runs_and_records_its_source(tmp_path: Path) -> None:
    yaml_path = tmp_path / "hand.yaml"
    yaml_path.write_text("name: x\n")

    class AddsHand:
        @hookspecs.hookimpl
        def dexonomy_register_hands(self, registry):
            registry.add("My-Hand", yaml_path)

    pm = plugins.new_plugin_manager(load_entry_points=False)
    pm.register(AddsHand(), name="adds_hand")
    regs = plugins.collect_registries(pm)
    entry = regs.hands.entry("my_hand")
    assert entry.item == yaml_path
    assert entry.source == "adds_hand"


def test_failing_plugin_is_named_in_the_error() -> None:
    class Broken:
        @hookspecs.hookimpl
        def dexonomy_register_sinks(self, registry):
            raise RuntimeError("boom")

    pm = plugins.new_plugin_manager(load_entry_points=False)
    pm.register(Broken(), name="broken")
    with pytest.raises(PluginError, match=r"'broken'.*boom"):
        plugins.collect_registries(pm)


def test_disable_plugins_env(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(plugins.DISABLE_ENV, "log_mcap, taxonomy_grasp")
    pm = plugins.new_plugin_manager()
    names = {i.name for i in plugins.plugin_infos(pm)}
    assert "log_mcap" not in names and "taxonomy_grasp" not in names
    assert "hands_builtin" in names


def test_registry_rejects_duplicates_and_lists_valid_names() -> None:
    reg: Registry[int] = Registry("widget")
    reg.add("Alpha", 1, source="p1")
    reg.add("beta-two", 2, source="p2")
    with pytest.raises(PluginError, match=r"registered twice.*p1.*p3"):
        reg.add("alpha", 3, source="p3")
    assert reg.get("BETA_TWO") == 2
    with pytest.raises(UnknownNameError) as err:
        reg.get("alpah")
    message = str(err.value)
    assert "alpha" in message and "beta_two" in message and "did you mean 'alpha'" in message


def test_stage_registry_kinds() -> None:
    reg = StageRegistry()
    reg.add("align", "warp", lambda config: None, source="p")
    with pytest.raises(PluginError, match="not one of"):
        reg.add("aling", "warp", lambda config: None, source="p")
    with pytest.raises(UnknownNameError, match="valid align stages: warp"):
        reg.get_stage("align", "nope")
    assert reg.get_stage("align", "WARP") is not None


def test_hand_registry_stores_paths(tmp_path: Path) -> None:
    reg = HandRegistry()
    reg.add("h", str(tmp_path / "hand.yaml"), source="s")
    assert isinstance(reg.get("h"), Path)


def _write_dist(site: Path, dist: str, module: str, body: str) -> None:
    """A real installed distribution: a dist-info folder with an entry point, and its module."""
    info = site / f"{dist}-0.0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.0.1\n")
    (info / "entry_points.txt").write_text(f"[dexonomy]\n{dist} = {module}\n")
    (site / f"{module}.py").write_text(textwrap.dedent(body))


def test_third_party_misspelled_hook_fails_the_cli(tmp_path: Path) -> None:
    _write_dist(
        tmp_path,
        "typo_plugin",
        "typo_plugin_mod",
        """
        from dexonomy_core.hookspecs import hookimpl

        @hookimpl
        def dexonomy_register_hand(registry):
            pass
        """,
    )
    env = {**_clean_env(), "PYTHONPATH": str(tmp_path)}
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "plugins"], env=env, capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "dexonomy_register_hand" in proc.stderr and "Traceback" not in proc.stderr
    env["DEXONOMY_DISABLE_PLUGINS"] = "typo_plugin"
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "plugins"], env=env, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    assert "disabled by DEXONOMY_DISABLE_PLUGINS: typo_plugin" in proc.stdout
    env["DEXONOMY_DISABLE_PLUGINS"] = "typo_plugin,log_mcp"  # a misspelled name disables nothing
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "plugins"],
        env={**env, "COLUMNS": "200"},
        capture_output=True,
        text=True,
    )
    assert "DEXONOMY_DISABLE_PLUGINS names no plugin log_mcp" in proc.stdout, proc.stdout


def _clean_env() -> dict[str, str]:
    import os

    return {k: v for k, v in os.environ.items() if k not in ("DEXONOMY_DISABLE_PLUGINS", "DEXONOMY_DEBUG")}


def test_a_hand_registered_under_another_name_or_a_relative_path_is_refused(tmp_path: Path) -> None:
    from dexonomy_core.paths import bundled_dir

    (tmp_path / "copy_hand.yaml").write_text((bundled_dir("hands") / "allegro" / "hand.yaml").read_text())
    _write_dist(
        tmp_path,
        "hand_copy",
        "hand_copy_mod",
        """
        from pathlib import Path
        from dexonomy_core.hookspecs import hookimpl

        @hookimpl
        def dexonomy_register_hands(registry):
            registry.add("allegro_copy", Path(__file__).with_name("copy_hand.yaml"))  # its name: is allegro
        """,
    )
    env = {**_clean_env(), "PYTHONPATH": str(tmp_path), "COLUMNS": "300"}
    run = [sys.executable, "-m", "dexonomy_core", "hands", "check", "allegro_copy"]
    proc = subprocess.run(run, env=env, capture_output=True, text=True)
    assert proc.returncode == 2, proc.stdout
    assert "field 'name': 'allegro', but its plugin registered this file as 'allegro_copy'" in proc.stderr
    (tmp_path / "hand_copy_mod.py").write_text(
        "from dexonomy_core.hookspecs import hookimpl\n\n@hookimpl\ndef dexonomy_register_hands(registry):\n"
        "    registry.add('rel', 'hands/rel/hand.yaml')\n"
    )
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "hands", "list"], env=env, capture_output=True, text=True
    )
    assert proc.returncode == 2 and "hands/rel/hand.yaml is a relative path" in proc.stderr, proc.stderr


def _offline_env(tmp_path: Path) -> dict[str, str]:
    """No hand model reachable: local roots that do not exist, downloads forbidden, an empty cache."""
    return {
        **_clean_env(),
        "MENAGERIE_ROOT": str(tmp_path / "no_menagerie"),
        "DEXONOMY_ASSETS": str(tmp_path / "no_assets"),
        "DEXONOMY_ASSETS_OFFLINE": "1",
        "XDG_CACHE_HOME": str(tmp_path / "cache"),
        "COLUMNS": "300",
    }


def test_hands_list_fails_when_no_hand_loads(tmp_path: Path) -> None:
    """Every model unreachable (offline, no local roots): the table says why, the exit code is 1."""
    env = _offline_env(tmp_path)
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "hands", "list"], env=env, capture_output=True, text=True
    )
    assert proc.returncode == 1 and "does not load" in proc.stdout, proc.stdout + proc.stderr


def test_templates_list_needs_no_hand_model(tmp_path: Path) -> None:
    """Listing reads the template files and hand descriptions only: it works offline."""
    env = _offline_env(tmp_path)
    proc = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "templates", "list", "--hand", "allegro"],
        env=env, capture_output=True, text=True,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "fingertip_wide" in proc.stdout and "index, middle, ring, thumb" in proc.stdout
