"""Built-in plugin ``validate_mujoco``: the validation stage on CPU MuJoCo (docs/protocol.md).

Registers the stage ``validate:mujoco``. Nothing heavy is imported here; MuJoCo is imported
when a stage is built.

Python API::

    from dexonomy_plugins.validate_mujoco import validate_dexgraspbench
    results = validate_dexgraspbench("exported/graspdata", hand="allegro", friction="hard", jobs=2)
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import StageRegistry


def _stage_factory(config: Any) -> Any:
    from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage

    return MujocoValidateStage(config)


@hookimpl
def dexonomy_register_stages(registry: StageRegistry) -> None:
    """Register ``validate:mujoco``."""
    registry.add("validate", "mujoco", _stage_factory)


@hookimpl
def dexonomy_register_commands(app: Any) -> None:
    """Add ``dexonomy validate`` (re-judge a run or DexGraspBench files)."""
    from dexonomy_plugins.validate_mujoco.cli import validate_command

    app.command("validate")(validate_command)


def validate_dexgraspbench(*args: Any, **kwargs: Any) -> Any:
    """Validate DexGraspBench-format grasp files; see :func:`.dexgraspbench.validate_dexgraspbench`."""
    from dexonomy_plugins.validate_mujoco.dexgraspbench import validate_dexgraspbench as impl

    return impl(*args, **kwargs)


__all__ = ["dexonomy_register_commands", "dexonomy_register_stages", "validate_dexgraspbench"]
