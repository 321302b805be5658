"""The plugin manager: loads every plugin of the entry-point group ``dexonomy``.

Built-in plugins (``plugins/`` in the repository, ``dexonomy_plugins`` once installed) are
declared in ``pyproject.toml`` and loaded through the very same path as a third-party
distribution's. ``DEXONOMY_DISABLE_PLUGINS=name,other`` skips plugins by entry-point name.
"""

from __future__ import annotations

import importlib.metadata
import os
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import pluggy

from dexonomy_core import hookspecs
from dexonomy_core.errors import PluginError
from dexonomy_core.registries import (
    ExecutorRegistry,
    ExporterRegistry,
    GraspReaderRegistry,
    HandRegistry,
    SinkRegistry,
    StageRegistry,
    TaxonomyRegistry,
)

ENTRY_POINT_GROUP = "dexonomy"
DISABLE_ENV = "DEXONOMY_DISABLE_PLUGINS"


@dataclass(frozen=True)
class PluginInfo:
    """What ``dexonomy plugins`` shows for one loaded plugin."""

    name: str
    module: str
    distribution: str
    version: str
    hooks: tuple[str, ...]


def disabled_plugin_names() -> set[str]:
    """Entry-point names listed in ``DEXONOMY_DISABLE_PLUGINS`` (comma separated)."""
    raw = os.environ.get(DISABLE_ENV, "")
    return {n.strip() for n in raw.split(",") if n.strip()}


def _entry_points() -> list[importlib.metadata.EntryPoint]:
    eps = importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)
    # The same distribution can be visible twice (an editable install plus a path entry):
    # keep the first of each name, as importlib does for console scripts.
    seen: dict[str, importlib.metadata.EntryPoint] = {}
    for ep in eps:
        seen.setdefault(ep.name, ep)
    return list(seen.values())


def new_plugin_manager(load_entry_points: bool = True) -> pluggy.PluginManager:
    """A fresh manager with the hookspecs added and (by default) every enabled plugin loaded.

    Raises:
        PluginError: a plugin failed to import or implements a hook that does not exist.
    """
    pm = pluggy.PluginManager(hookspecs.PROJECT_NAME)
    pm.add_hookspecs(hookspecs)
    if load_entry_points:
        disabled = disabled_plugin_names()
        for ep in _entry_points():
            if ep.name in disabled:
                pm.set_blocked(ep.name)
                continue
            try:
                plugin = ep.load()
            except Exception as exc:
                dist = ep.dist.name if ep.dist else "?"
                raise PluginError(
                    f"plugin {ep.name!r} ({ep.value}, from {dist}) failed to import: {exc}",
                    f"fix or uninstall it, or skip it with {DISABLE_ENV}={ep.name}",
                ) from exc
            _register(pm, plugin, ep.name)
            pm._dexonomy_dists = getattr(pm, "_dexonomy_dists", {})  # type: ignore[attr-defined]
            pm._dexonomy_dists[ep.name] = ep.dist  # type: ignore[attr-defined]
    check_pending(pm)
    return pm


def _hook_names() -> list[str]:
    return sorted(n for n in dir(hookspecs) if n.startswith(f"{hookspecs.PROJECT_NAME}_"))


def _register(pm: pluggy.PluginManager, plugin: object, name: str) -> None:
    """Register one plugin; every way a hook can be wrong is a PluginError naming the plugin.

    pluggy ignores a function that lacks the ``@hookimpl`` marker: one named like a hook would
    silently do nothing, so it is refused here. A hook whose arguments differ from the hookspec
    (pluggy's PluginValidationError) is reported in one line.
    """
    marker = f"{hookspecs.PROJECT_NAME}_impl"
    for attr in sorted(dir(plugin)):
        value = getattr(plugin, attr, None)
        if attr.startswith(f"{hookspecs.PROJECT_NAME}_") and callable(value) and not hasattr(value, marker):
            if getattr(value, "__module__", None) != getattr(plugin, "__name__", None):
                continue  # imported from elsewhere (e.g. the hookspecs themselves)
            raise PluginError(
                f"plugin {name!r}: {attr} is not decorated with @hookimpl, so it would never be called",
                "decorate it: from dexonomy_core.hookspecs import hookimpl; @hookimpl",
            )
    try:
        pm.register(plugin, name=name)
    except pluggy.PluginValidationError as exc:
        detail = str(exc).strip().splitlines()[-1].strip()  # pluggy's last line says what is wrong
        raise PluginError(
            f"plugin {name!r}: {detail}",
            "give the hook the arguments of its hookspec in dexonomy_core.hookspecs",
        ) from None


def check_pending(pm: pluggy.PluginManager) -> None:
    """Reject hook implementations that match no hookspec (a misspelled hook name)."""
    import difflib

    for hook_name in sorted(pm.hook.__dict__):
        caller = getattr(pm.hook, hook_name)
        if hook_name.startswith("_") or caller.spec is not None:
            continue
        for impl in caller.get_hookimpls():
            if getattr(impl, "opts", {}).get("optionalhook"):
                continue
            close = difflib.get_close_matches(hook_name, _hook_names(), n=1)
            hint = f"did you mean {close[0]!r}? " if close else ""
            raise PluginError(
                f"plugin {impl.plugin_name!r}: unknown hook {hook_name!r}",
                f"{hint}rename it to one of the hooks in dexonomy_core.hookspecs: {', '.join(_hook_names())}",
            )
    try:
        pm.check_pending()
    except pluggy.PluginValidationError as exc:
        raise PluginError(
            f"{exc}", "rename the function to one of the hooks in dexonomy_core.hookspecs"
        ) from exc


@lru_cache(maxsize=1)
def plugin_manager() -> pluggy.PluginManager:
    """The process-wide plugin manager (loaded once)."""
    return new_plugin_manager()


def reset() -> None:
    """Forget the loaded plugins and registries (tests, and after installing a plugin)."""
    plugin_manager.cache_clear()
    registries.cache_clear()


def plugin_infos(pm: pluggy.PluginManager | None = None) -> list[PluginInfo]:
    """Every loaded plugin with its hooks and distribution, for ``dexonomy plugins``."""
    pm = pm or plugin_manager()
    dists = getattr(pm, "_dexonomy_dists", {})
    infos = []
    for name, plugin in pm.list_name_plugin():
        if plugin is None:
            continue
        hooks = tuple(sorted(h.name for h in (pm.get_hookcallers(plugin) or [])))
        dist = dists.get(name)
        infos.append(
            PluginInfo(
                name=name,
                module=getattr(plugin, "__name__", type(plugin).__name__),
                distribution=dist.name if dist else "(registered in process)",
                version=dist.version if dist else "",
                hooks=hooks,
            )
        )
    return infos


@dataclass
class Registries:
    """Everything the plugins registered."""

    hands: HandRegistry = field(default_factory=HandRegistry)
    taxonomy: TaxonomyRegistry = field(default_factory=TaxonomyRegistry)
    stages: StageRegistry = field(default_factory=StageRegistry)
    sinks: SinkRegistry = field(default_factory=SinkRegistry)
    grasp_readers: GraspReaderRegistry = field(default_factory=GraspReaderRegistry)
    exporters: ExporterRegistry = field(default_factory=ExporterRegistry)
    executors: ExecutorRegistry = field(default_factory=ExecutorRegistry)


def collect_registries(pm: pluggy.PluginManager) -> Registries:
    """Call every ``dexonomy_register_*`` hook once, recording which plugin added what."""
    regs = Registries()
    for hook_name, registry in (
        ("dexonomy_register_hands", regs.hands),
        ("dexonomy_register_taxonomy", regs.taxonomy),
        ("dexonomy_register_stages", regs.stages),
        ("dexonomy_register_sinks", regs.sinks),
        ("dexonomy_register_grasp_readers", regs.grasp_readers),
        ("dexonomy_register_exporters", regs.exporters),
        ("dexonomy_register_executors", regs.executors),
    ):
        hook: Any = getattr(pm.hook, hook_name)
        for impl in reversed(hook.get_hookimpls()):  # registration order, not LIFO
            registry.current_source = impl.plugin_name
            try:
                impl.function(registry=registry)
            except PluginError:
                raise
            except Exception as exc:
                raise PluginError(
                    f"plugin {impl.plugin_name!r} failed in {hook_name}: {exc}",
                    f"fix the plugin or skip it with {DISABLE_ENV}={impl.plugin_name}",
                ) from exc
    return regs


@lru_cache(maxsize=1)
def registries() -> Registries:
    """The process-wide registries, filled from the process-wide plugin manager."""
    return collect_registries(plugin_manager())


def or_installed(given: Registries | None) -> Registries:
    """``given`` registries, else those of the installed plugins (:func:`registries`): the
    default of every API that takes the registries it looks names up in."""
    return given if given is not None else registries()
