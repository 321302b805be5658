"""Built-in plugin ``export_parquet``: a run's or a build's grasps as Parquet tables, one row per
grasp (``dexonomy export parquet RUN_OR_DATASET --out DIR``), the format pandas, polars and
Hugging Face ``datasets`` read directly. Nothing heavy is imported here."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.registries import ExporterRegistry


def export(run: Any, out_dir: Any, **options: Any) -> Any:
    """The registered exporter: :func:`.writer.export_parquet`."""
    from dexonomy_plugins.export_parquet.writer import export_parquet

    return export_parquet(run, out_dir, **options)


def export_flat(run: Any, out_dir: Any, **options: Any) -> Any:
    """The registered exporter ``parquet-flat``: the ``flat`` layout (Hugging Face datasets)."""
    return export(run, out_dir, **options, layout="flat")


@hookimpl
def dexonomy_register_exporters(registry: ExporterRegistry) -> None:
    registry.add("parquet", export)
    registry.add("parquet-flat", export_flat)
