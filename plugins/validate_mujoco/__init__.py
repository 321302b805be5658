"""Built-in plugin ``validate_mujoco``: the validation stage on CPU MuJoCo (docs/protocol.md).

Registers the stage ``validate:mujoco`` and the grasp reader ``dexgraspbench`` (files of
BODex, DexGraspNet, the reference code or ``dexonomy export``). Nothing heavy is imported here;
MuJoCo is imported when a stage is built. Runs and grasp files alike are re-judged through
:func:`dexonomy_core.validation.validate` (``dexonomy validate``)::

    from dexonomy_core.validation import validate
    report = validate("exported/graspdata", hand="allegro", friction="hard", jobs=2)
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import GraspReaderRegistry, StageRegistry


def _stage_factory(config: Any) -> Any:
    from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage

    return MujocoValidateStage(config)


@hookimpl
def dexonomy_register_stages(registry: StageRegistry) -> None:
    """Register ``validate:mujoco``."""
    registry.add("validate", "mujoco", _stage_factory)


DEXGRASPBENCH_FORCE_FRAME = "world"
"""The frame whose axes the six forces follow for DexGraspBench files: the file's world, as
DexGraspBench applies them (one definition for the lazy reader here and the real one)."""


class _LazyDexGraspBenchReader:
    """The DexGraspBench reader, imported when first used (plugins load for ``--help`` too)."""

    force_frame = DEXGRASPBENCH_FORCE_FRAME

    def claims(self, paths: Any) -> bool:
        return bool(self._impl().claims(paths))

    def read(self, paths: Any, hand: str) -> Any:
        return self._impl().read(paths, hand)

    @staticmethod
    def _impl() -> Any:
        from dexonomy_plugins.validate_mujoco.dexgraspbench import DexGraspBenchReader

        return DexGraspBenchReader()


@hookimpl
def dexonomy_register_grasp_readers(registry: GraspReaderRegistry) -> None:
    """Register the ``dexgraspbench`` grasp-file reader."""
    registry.add("dexgraspbench", _LazyDexGraspBenchReader())


__all__ = [
    "DEXGRASPBENCH_FORCE_FRAME",
    "dexonomy_register_grasp_readers",
    "dexonomy_register_stages",
]
