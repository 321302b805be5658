"""Plugin ``validate_mjwarp``: the validation stage on MuJoCo Warp (GPU, or Warp's CPU device).

Registers the stage ``validate:mjwarp``: the protocol of ``validate:mujoco`` (docs/protocol.md)
with many grasps as the worlds of one MuJoCo Warp batch. Needs the optional ``mujoco-warp``
(``pip install 'dexonomy[gpu]'``); nothing heavy is imported here::

    from dexonomy_core.validation import validate
    report = validate("runs/a", validator="mjwarp", config={"device": "cuda"})
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import StageRegistry


def _stage_factory(config: Any) -> Any:
    from dexonomy_plugins.validate_mjwarp.stage import MjwarpValidateStage

    return MjwarpValidateStage(config)


@hookimpl
def dexonomy_register_stages(registry: StageRegistry) -> None:
    """Register ``validate:mjwarp``."""
    registry.add("validate", "mjwarp", _stage_factory)


__all__ = ["dexonomy_register_stages"]
