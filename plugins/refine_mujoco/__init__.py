"""Built-in plugin ``refine_mujoco``: simulation-based local refinement in MuJoCo (METHOD.md §4).

Registers the stage ``refine:mujoco`` (:class:`~dexonomy_plugins.refine_mujoco.stage.MujocoRefineStage`).
Nothing heavy is imported here; MuJoCo and coal are imported when a stage runs.

Python API::

    from dexonomy_core.hand import load_hand
    from dexonomy_plugins.refine_mujoco.engine import Refiner

    refiner = Refiner(load_hand("allegro"))
    outcome = refiner.refine(template, T_world_obj, pieces, key=("box", 0.05), torque_length=0.05)
    outcome.passed, outcome.reason, outcome.grasp, outcome.pregrasp, outcome.squeeze
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import StageRegistry


def _stage_factory(config: Any) -> Any:
    from dexonomy_plugins.refine_mujoco.stage import MujocoRefineStage

    return MujocoRefineStage(config)


@hookimpl
def dexonomy_register_stages(registry: StageRegistry) -> None:
    """Register ``refine:mujoco``."""
    registry.add("refine", "mujoco", _stage_factory, default_for=("cpu", "cuda"))


__all__ = ["dexonomy_register_stages"]
