"""Grasp records as Parquet: one row per grasp, one file per hand and grasp type.

Layouts: ``hive`` (exporter ``parquet``), ``OUT/hand=<hand>/grasp_type=<type>/grasps.parquet``:
pandas and polars read the folder as one table with ``hand`` and ``grasp_type`` columns from
the folder names; ``flat`` (exporter ``parquet-flat``), ``OUT/<hand>__<type>.parquet`` with
``hand`` and ``grasp_type`` columns in the files: Hugging Face ``datasets``
(``load_dataset("parquet", data_dir=OUT)``), which reads no Hive partitions, and any Parquet
reader. Each file's schema metadata holds ``joint_names`` (the order of every ``*_qpos``).
Units: metres, radians, quaternions w, x, y, z; frames as in the records (docs/dataset.md).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.build import iter_grasps, run_folders
from dexonomy_core.errors import ConfigError
from dexonomy_core.export import ExportReport, PathLike

POSES = ("pregrasp", "grasp", "squeeze")
CONTACT_FIELDS = ("link", "point_link", "normal_link", "point_obj", "distance", "normal_force")


LAYOUTS = ("hive", "flat")


def _schema(metric_names: list[str], joint_names: list[str], flat: bool = False) -> Any:
    import pyarrow as pa

    f64 = pa.float64()
    fields = [pa.field("hand", pa.string()), pa.field("grasp_type", pa.string())] if flat else []
    fields += [
        pa.field("id", pa.string()),
        pa.field("object_id", pa.string()),
        pa.field("object_scale", f64),
        pa.field("template", pa.string()),
        pa.field("n_evo", pa.int64()),
        pa.field("success", pa.bool_()),
        pa.field("failed_stage", pa.string()),
        pa.field("reason", pa.string()),
        pa.field("T_world_obj", pa.list_(f64, 7)),
    ]
    for label in POSES:
        fields += [pa.field(f"{label}_root_pose", pa.list_(f64, 7)), pa.field(f"{label}_qpos", pa.list_(f64))]
    contact = pa.struct(
        [
            ("link", pa.string()),
            ("point_link", pa.list_(f64, 3)),
            ("normal_link", pa.list_(f64, 3)),
            ("point_obj", pa.list_(f64, 3)),
            ("distance", f64),
            ("normal_force", f64),
        ]
    )
    fields += [
        pa.field("contacts", pa.list_(contact)),
        pa.field("displacement", pa.list_(f64, 6)),
        pa.field("rotation", pa.list_(f64, 6)),
        pa.field("penetration", f64),
    ]
    fields += [pa.field(f"metric_{m}", f64) for m in metric_names]
    return pa.schema(fields, metadata={"joint_names": json.dumps(joint_names), "units": "m, rad, quat wxyz"})


def _row(g: Any, metric_names: list[str], flat: bool = False) -> dict[str, Any]:
    failed = g.failed_stage
    v = g.validation
    row: dict[str, Any] = {"hand": g.hand, "grasp_type": g.grasp_type} if flat else {}
    row |= {
        "id": g.id,
        "object_id": g.object_id,
        "object_scale": g.object_scale,
        "template": g.template,
        "n_evo": g.n_evo,
        "success": g.success,
        "failed_stage": failed.stage if failed is not None else None,
        "reason": (failed.reason if failed is not None else (v.reason if v is not None else "")) or None,
        "T_world_obj": g.T_world_obj.tolist(),
        "contacts": [{k: _plain(getattr(c, k)) for k in CONTACT_FIELDS} for c in g.contacts],
        "displacement": v.displacement.tolist() if v is not None else None,
        "rotation": v.rotation.tolist() if v is not None else None,
        "penetration": v.penetration if v is not None else None,
    }
    for label in POSES:
        pose = getattr(g, label)
        row[f"{label}_root_pose"] = pose.root_pose.tolist() if pose is not None else None
        row[f"{label}_qpos"] = pose.qpos.tolist() if pose is not None else None
    metrics = g.metrics or {}
    row.update({f"metric_{m}": metrics.get(m) for m in metric_names})
    return row


def _plain(value: Any) -> Any:
    return value.tolist() if hasattr(value, "tolist") else value


def _partition_columns(
    folders: list[Path], successes_only: bool
) -> tuple[dict[tuple[str, str], set[str]], dict[str, list[str]]]:
    """The metric names of each (hand, type) partition and the joint names of each hand, from
    the datasets' columns (no records built: the rows are read once, by the export itself)."""
    from dexonomy_core.dataset import load_run

    metric_names: dict[tuple[str, str], set[str]] = {}
    joints: dict[str, list[str]] = {}
    for folder in folders:
        c = load_run(folder).columns
        rows = np.asarray(c["success"], bool) if successes_only else np.ones(len(c["id"]), bool)
        hands, types = np.asarray(c["hand"])[rows], np.asarray(c["grasp_type"])[rows]
        present = np.asarray(c["metrics_present"], bool)[rows]
        named = np.asarray(c["has_joint_names"], bool)[rows]
        for hand, gtype in {(str(h), str(t)) for h, t in zip(hands, types, strict=True)}:
            mine = (hands == hand) & (types == gtype)
            names = np.asarray(c["metric_names"])[present[mine].any(axis=0)]
            metric_names.setdefault((hand, gtype), set()).update(str(n) for n in names)
            if named[mine].any():
                joints.setdefault(hand, [str(j) for j in c["joint_names"]])
    return metric_names, joints


def export_parquet(
    run: PathLike,
    out_dir: PathLike,
    *,
    objects_dir: PathLike | None = None,
    successes_only: bool = True,
    overwrite: bool = False,
    hand: str | None = None,
    rows_per_group: int = 65536,
    layout: str = "hive",
) -> ExportReport:
    """Write the grasps of a run or build folder as Parquet (streamed: memory is one row group),
    in one of :data:`LAYOUTS` (module docstring).

    Raises:
        ConfigError: pyarrow is missing, the source is not a run or build, or ``out_dir`` is
            not empty (without ``overwrite``).
    """
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        raise ConfigError("the parquet export needs pyarrow", "pip install 'dexonomy[parquet]'") from None
    del objects_dir, hand  # the records carry their object and hand
    if layout not in LAYOUTS:
        raise ConfigError(f"no Parquet layout {layout!r}", f"use one of: {', '.join(LAYOUTS)}")
    flat = layout == "flat"
    source, out = Path(run), Path(out_dir)
    folders = run_folders(source)  # a folder that is neither is an error before ``out_dir`` is touched
    if out.exists() and any(out.iterdir()):
        if not overwrite:
            raise ConfigError(f"{out} is not empty", "give an empty folder, or --overwrite")
        shutil.rmtree(out)
    metric_names, joints = _partition_columns(folders, successes_only)
    report = ExportReport(out_dir=out, rows=0)
    writers: dict[tuple[str, str], Any] = {}
    pending: dict[tuple[str, str], list[dict[str, Any]]] = {}
    names = {k: sorted(v) for k, v in metric_names.items()}

    def flush(key: tuple[str, str]) -> None:
        rows = pending.pop(key, [])
        if rows:
            writers[key].write_table(pa.Table.from_pylist(rows, schema=writers[key].schema))

    try:
        for g in iter_grasps(source):
            if successes_only and not g.success:
                report.skipped[g.id] = "not a success"
                continue
            key = (g.hand, g.grasp_type)
            if key not in writers:
                path = (
                    out / f"{key[0]}__{key[1]}.parquet"
                    if flat
                    else out / f"hand={key[0]}" / f"grasp_type={key[1]}" / "grasps.parquet"
                )
                path.parent.mkdir(parents=True, exist_ok=True)
                writers[key] = pq.ParquetWriter(path, _schema(names[key], joints.get(key[0], []), flat))
                report.files.append(path)
                report.ids.append(f"{key[0]}/{key[1]}")
            pending.setdefault(key, []).append(_row(g, names[key], flat))
            report.rows = (report.rows or 0) + 1
            if len(pending[key]) >= rows_per_group:
                flush(key)
        for key in list(pending):
            flush(key)
    finally:
        for w in writers.values():
            w.close()
    return report
