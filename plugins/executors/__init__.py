"""Built-in plugin ``executors``: the build executors ``local`` (worker processes on this
machine) and ``ray`` (an embedded Ray, or a cluster's). Nothing heavy is imported here."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import ExecutorRegistry


def _local(options: Any) -> Any:
    from dexonomy_plugins.executors.local import LocalExecutor

    return LocalExecutor(options)


def _ray(options: Any) -> Any:
    from dexonomy_plugins.executors.ray_executor import RayExecutor

    return RayExecutor(options)


@hookimpl
def dexonomy_register_executors(registry: ExecutorRegistry) -> None:
    registry.add("local", _local)
    registry.add("ray", _ray)
