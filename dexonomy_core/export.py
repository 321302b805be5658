"""Exporting a run's grasps in another tool's format: the exporter contract.

An exporter is registered under a format name (``dexonomy_register_exporters``) and called as
``exporter(run_dir, out_dir, objects_dir=..., successes_only=..., overwrite=..., hand=...)``;
``dexonomy export FORMAT RUN_DIR --out DIR`` runs it::

    from dexonomy_core.export import export
    report = export("dexgraspbench", "out/run", "out/dgb")
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from dexonomy_core.registries import ExporterRegistry

PathLike = str | os.PathLike[str]


@dataclass
class ExportReport:
    """What an export wrote.

    Attributes:
        out_dir: the export root.
        files: the files written, in dataset order.
        ids: what each file holds: its grasp's id (a file per grasp), or its partition
            (``hand/grasp_type``, a table per partition).
        skipped: grasps not exported, id -> reason (e.g. not a success, no pose).
        rows: grasps written, for a format with many per file (``None``: one per file).
    """

    out_dir: Path
    files: list[Path] = field(default_factory=list)
    ids: list[str] = field(default_factory=list)
    skipped: dict[str, str] = field(default_factory=dict)
    rows: int | None = None

    @property
    def grasps(self) -> int:
        """Grasps written."""
        return len(self.files) if self.rows is None else self.rows

    def to_dict(self) -> dict[str, Any]:
        return {
            "out_dir": str(self.out_dir),
            "count": len(self.files),
            "grasps": self.grasps,
            "files": {str(p.relative_to(self.out_dir)): i for p, i in zip(self.files, self.ids, strict=True)},
            "skipped": dict(self.skipped),
        }


class Exporter(Protocol):
    """Writes a run's grasps in one format."""

    def __call__(
        self,
        run: PathLike,
        out_dir: PathLike,
        *,
        objects_dir: PathLike | None = None,
        successes_only: bool = True,
        overwrite: bool = False,
        hand: str | None = None,
    ) -> ExportReport:
        """Export ``run`` into ``out_dir``; raise a :class:`~dexonomy_core.errors.DexonomyError`
        (one line, with a fix) for anything the user can correct."""
        ...


def export(
    fmt: str,
    run: PathLike,
    out_dir: PathLike,
    *,
    objects_dir: PathLike | None = None,
    successes_only: bool = True,
    overwrite: bool = False,
    hand: str | None = None,
    exporters: ExporterRegistry | None = None,
) -> ExportReport:
    """Export ``run`` with the exporter registered as ``fmt`` (``exporters`` default: the
    plugins' registry). Raises UnknownNameError, listing the formats, for an unknown ``fmt``."""
    from dexonomy_core.plugins import or_installed

    exporter = (exporters if exporters is not None else or_installed(None).exporters).get(fmt)
    return exporter(
        run, out_dir, objects_dir=objects_dir, successes_only=successes_only, overwrite=overwrite, hand=hand
    )
