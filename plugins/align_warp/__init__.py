"""Built-in plugin align_warp: the global-alignment stage on Warp (CPU and CUDA).

Registers ``align:warp`` (see :func:`dexonomy_plugins.align_warp.stage.make_stage`). Nothing heavy
is imported here: warp is imported when the stage runs.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import StageRegistry


def _factory(config: Any) -> Any:
    from dexonomy_plugins.align_warp.stage import make_stage

    return make_stage(config)


@hookimpl
def dexonomy_register_stages(registry: StageRegistry) -> None:
    registry.add("align", "warp", _factory, default_for=("cpu", "cuda"))
