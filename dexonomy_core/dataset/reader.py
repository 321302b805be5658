"""Read a run's dataset: a columnar view (numpy arrays) for fast scans, records on demand."""

from __future__ import annotations

import functools
import json
import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.dataset.schema import COLUMNS, DatasetError, UnitKey, decode_grasps
from dexonomy_core.dataset.writer import dataset_dir, orphan_shards, read_manifest, read_shard, shard_units


@dataclass(frozen=True)
class UnitInfo:
    """One committed unit.

    Attributes:
        key: the unit key.
        shard: file name of the shard that holds it.
        records: number of attempts of the unit.
        stats: the unit's plain-JSON extras (``stage_counts``, ``seconds_by_stage``, ...).
        templates: ``GraspTemplate.to_dict()`` of the templates evolved in the unit.
    """

    key: UnitKey
    shard: str
    records: int
    stats: dict[str, Any]
    templates: list[dict[str, Any]]


def _concat_rows(parts: list[np.ndarray], name: str) -> np.ndarray:
    if not parts:
        return np.zeros(0)
    if parts[0].dtype.kind == "U":
        width = max(p.dtype.itemsize for p in parts) // 4
        return np.concatenate([p.astype(f"<U{max(width, 1)}") for p in parts])
    return np.concatenate(parts)


class RunDataset:
    """The dataset of one run, as committed on disk (read-only).

    ``columns`` concatenates every shard (same names as the shard columns, see
    ``docs/dataset.md``; ``unit`` indexes :attr:`units`; ``contact.offset`` /
    ``verdict.offset`` are rebased to the concatenated contact/verdict rows; ``metrics`` has
    the union of metric names, NaN where a shard lacked one). Records are rebuilt on demand.

    Attributes:
        folder: the dataset folder.
        manifest: the manifest (plus orphan shards adopted in memory, see the writer).
        shards: shard file names, in commit order.
    """

    def __init__(self, folder: Path, manifest: dict[str, Any], shards: list[str]) -> None:
        self.folder = folder
        self.manifest = manifest
        self.shards = shards

    # ------------------------------------------------------------------ metadata

    @property
    def meta(self) -> dict[str, Any]:
        """The run description the orchestrator stored (hand, type, friction, seed...)."""
        return dict(self.manifest.get("meta") or {})

    @property
    def hand(self) -> str | None:
        return self.manifest.get("hand") or self.meta.get("hand")

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(self.manifest.get("joint_names") or ())

    def __len__(self) -> int:
        return len(self.columns["id"])

    # ------------------------------------------------------------------ columns

    @functools.cached_property
    def _shard_columns(self) -> list[dict[str, np.ndarray]]:
        entries = {s["file"]: s for s in self.manifest["shards"]}
        return [read_shard(self.folder / name, entries.get(name)) for name in self.shards]

    @functools.cached_property
    def columns(self) -> dict[str, np.ndarray]:
        """Every column, concatenated over shards (read-only arrays)."""
        parts = self._shard_columns
        joint_names = self.joint_names
        for p, name in zip(parts, self.shards, strict=True):
            names = tuple(str(s) for s in p["joint_names"])
            if names and joint_names and names != joint_names:
                raise DatasetError(
                    f"{self.folder / name}: joints differ from the manifest", "rebuild the manifest"
                )
        metric_names = sorted({str(m) for p in parts for m in p["metric_names"]})
        out: dict[str, np.ndarray] = {
            "joint_names": np.array(joint_names, dtype=np.str_) if joint_names else np.zeros(0, "<U1"),
            "metric_names": np.array(metric_names, dtype=np.str_) if metric_names else np.zeros(0, "<U1"),
        }
        n = len(joint_names)
        unit_base = 0
        contact_base = 0
        verdict_base = 0
        acc: dict[str, list[np.ndarray]] = {k: [] for k in COLUMNS if k not in out}
        for p in parts:
            N = len(p["id"])
            for name in acc:
                value = p[name]
                if name == "unit":
                    value = value + unit_base
                elif name in ("contact.offset", "verdict.offset"):
                    base = contact_base if name.startswith("contact") else verdict_base
                    value = (value if not acc[name] else value[1:]) + base
                elif name in ("metrics", "metrics_present"):
                    full = np.full((N, len(metric_names)), np.nan if name == "metrics" else False)
                    for j, m in enumerate(p["metric_names"]):
                        full[:, metric_names.index(str(m))] = value[:, j]
                    value = full.astype(value.dtype)
                elif name.endswith(".qpos") and value.shape[1] != n:
                    value = np.full((N, n), np.nan)  # a shard with no refined record has n = 0
                acc[name].append(value)
            unit_base += len(p["unit.object_id"])
            contact_base += len(p["contact.link"])
            verdict_base += len(p["verdict.stage"])
        for name, chunks in acc.items():
            if chunks:
                out[name] = _concat_rows(chunks, name)
            else:
                out[name] = _empty_column(name, n, len(metric_names))
        for arr in out.values():
            arr.setflags(write=False)
        return out

    # ------------------------------------------------------------------ records

    def grasps(self, rows: np.ndarray | list[int] | None = None) -> list[Any]:
        """:class:`~dexonomy_core.records.Grasp` records (all, or the given rows / a bool mask)."""
        cols = self.columns
        if rows is not None:
            arr = np.asarray(rows)
            if arr.dtype == bool:
                arr = np.flatnonzero(arr)
            rows = [int(i) for i in arr]
        return decode_grasps(cols, rows)

    def __iter__(self) -> Iterator[Any]:
        cols = self.columns
        for i in range(len(self)):
            yield decode_grasps(cols, [i])[0]

    def successes(self) -> list[Any]:
        """The successful grasps (validated, no stage dropped them)."""
        return self.grasps(self.columns["success"])

    # ------------------------------------------------------------------ units and templates

    @functools.cached_property
    def units(self) -> list[UnitInfo]:
        """Every committed unit, in commit order."""
        out = []
        entries = {s["file"]: s for s in self.manifest["shards"]}
        for name, p in zip(self.shards, self._shard_columns, strict=True):
            counts = np.bincount(p["unit"], minlength=len(p["unit.object_id"]))
            timings = entries.get(name, {}).get("unit_timings") or []
            for j, key in enumerate(shard_units(p)):
                out.append(
                    UnitInfo(
                        key=key,
                        shard=name,
                        records=int(counts[j]),
                        stats={
                            **json.loads(str(p["unit.stats"][j])),
                            **(timings[j] if j < len(timings) else {}),
                        },
                        templates=json.loads(str(p["unit.templates"][j])),
                    )
                )
        return out

    def done_keys(self) -> set[UnitKey]:
        """Keys of every committed unit."""
        return {UnitKey.from_list(k) for s in self.manifest["shards"] for k in s["units"]}

    def templates(self) -> list[Any]:
        """Templates evolved during the run (GraspTemplate records), in the order they were made."""
        from dexonomy_core.records import GraspTemplate

        return [GraspTemplate.from_dict(t) for u in self.units for t in u.templates]


def _empty_column(name: str, n: int, k: int) -> np.ndarray:
    dtype, shape, _ = COLUMNS[name]
    np_dtype: Any = {"str": "<U1", "float64": np.float64, "int64": np.int64, "bool": bool}[dtype]
    dims: tuple[int, ...]
    if shape == "(N + 1,)":
        dims = (1,)
    elif shape.count(",") == 1 and shape.endswith(",)"):
        dims = (0,)
    else:
        inner = shape.strip("()").split(", ")[1]
        dims = (0, {"n": n, "K": k}.get(inner, int(inner) if inner.isdigit() else 0))
    return np.zeros(dims, dtype=np_dtype)


def load_run(run_dir: str | os.PathLike[str], *, verify: bool = False) -> RunDataset:
    """Open the dataset of a run folder (or a dataset folder) for reading.

    Shards renamed into place but not yet in the manifest (a writer killed between the two
    renames) are included, as the next writer will adopt them; temporary files are ignored.
    Nothing on disk is changed, and a writer may be appending meanwhile (the view is the
    state at the time of this call).

    Args:
        run_dir: ``RUN_DIR`` (with ``RUN_DIR/dataset/manifest.json``) or the dataset folder.
        verify: check every shard's size and SHA-256 against the manifest now (they are
            checked anyway when the columns are first read).

    Raises:
        DatasetError: no dataset there, an unreadable or mismatching shard.
    """
    folder = dataset_dir(run_dir)
    manifest = read_manifest(folder)
    if manifest is None:
        root = Path(run_dir)
        if not root.exists():
            raise DatasetError(
                f"{run_dir}: no such folder", "give a run folder written by `dexonomy synth --out`"
            )
        inside = sorted(p.parent.parent.name for p in root.glob("*/dataset/manifest.json"))
        if inside:
            shown = ", ".join(inside[:5]) + (f" and {len(inside) - 5} more" if len(inside) > 5 else "")
            raise DatasetError(
                f"{run_dir} is a folder of runs, not a run", f"give one of them: {run_dir}/{{{shown}}}"
            )
        raise DatasetError(
            f"{run_dir}: no dataset (no {folder / 'manifest.json'})", "run `dexonomy synth --out` there first"
        )
    shards = [s["file"] for s in manifest["shards"]]
    known = {tuple(k) for s in manifest["shards"] for k in s["units"]}
    for path in orphan_shards(folder, manifest):
        cols = read_shard(path)
        keys = [k.to_list() for k in shard_units(cols)]
        if any(tuple(k) in known for k in keys):
            continue
        manifest["shards"].append({"file": path.name, "records": len(cols["id"]), "units": keys})
        shards.append(path.name)
        known.update(tuple(k) for k in keys)
    ds = RunDataset(folder, manifest, shards)
    if verify:
        _ = ds._shard_columns
    return ds
