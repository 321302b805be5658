"""Built-in plugin ``validate_mujoco``: the validation stage on CPU MuJoCo (docs/protocol.md).

Registers the stage ``validate:mujoco``. Nothing heavy is imported here;
MuJoCo is imported when a stage is built. Runs and grasp files alike are re-judged through
:func:`dexonomy_core.validation.validate` (``dexonomy validate``)::

    from dexonomy_core.validation import validate
    report = validate("exported/graspdata", hand="allegro", friction="hard", jobs=2)  # any reader's files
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
    registry.add("validate", "mujoco", _stage_factory, default_for=("cpu",))


__all__ = ["dexonomy_register_stages"]
