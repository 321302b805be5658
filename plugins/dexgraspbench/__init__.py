"""Built-in plugin ``dexgraspbench``: the DexGraspBench grasp-file format, both ways.

Registers the exporter ``dexgraspbench`` (``dexonomy export dexgraspbench RUN --out DIR``,
:func:`.writer.export_dexgraspbench`) and the grasp reader ``dexgraspbench`` (``dexonomy
validate FILES --hand H``, :class:`.reader.DexGraspBenchReader`). The key list, the root-frame
convention and the force frame are defined once, in :mod:`.format`. Nothing heavy is imported
here (plugins load for ``--help`` too).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import ExporterRegistry, GraspReaderRegistry

FORCE_FRAME = "world"
"""The frame whose axes the six test forces follow for these files: the file's world, as
DexGraspBench applies them (defined here so that registering the reader imports nothing)."""


def export(run: Any, out_dir: Any, **options: Any) -> Any:
    """The registered exporter: :func:`.writer.export_dexgraspbench`."""
    from dexonomy_plugins.dexgraspbench.writer import export_dexgraspbench

    return export_dexgraspbench(run, out_dir, **options)


class _LazyReader:
    """The reader, imported when first used."""

    force_frame = FORCE_FRAME

    def claims(self, paths: Any) -> bool:
        return bool(self._impl().claims(paths))

    def read(self, paths: Any, hand: str) -> Any:
        return self._impl().read(paths, hand)

    @staticmethod
    def _impl() -> Any:
        from dexonomy_plugins.dexgraspbench.reader import DexGraspBenchReader

        return DexGraspBenchReader()


@hookimpl
def dexonomy_register_exporters(registry: ExporterRegistry) -> None:
    """Register the ``dexgraspbench`` exporter."""
    registry.add("dexgraspbench", export)


@hookimpl
def dexonomy_register_grasp_readers(registry: GraspReaderRegistry) -> None:
    """Register the ``dexgraspbench`` grasp-file reader."""
    registry.add("dexgraspbench", _LazyReader())


__all__ = ["FORCE_FRAME", "dexonomy_register_exporters", "dexonomy_register_grasp_readers", "export"]
