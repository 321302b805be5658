"""The columnar layout of a dataset shard, and the exact conversion records <-> columns.

A shard is one ``.npz`` file (plain numpy arrays, loaded with ``allow_pickle=False``) holding
the attempts of one or more *units* (``(object, scale, epoch, attempt)``). Every record field of
:class:`~dexonomy_core.records.Grasp` has a column, so :func:`decode_grasps` rebuilds records
equal to the ones written. The full column list, with dtypes, shapes and units, is
:data:`COLUMNS` and ``docs/dataset.md``.

Shapes: N records, U units, M contacts (all records), V verdicts (all records), n joints,
K metric names of the shard.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from dexonomy_core.errors import DexonomyError

SCHEMA_VERSION = 1
"""Version of the shard columns and the manifest; bump on any incompatible change."""

FORMAT_NAME = "dexonomy.dataset"
"""``format`` field of the manifest."""

POSE_LABELS = ("pregrasp", "grasp", "squeeze")
"""The three hand poses of a record, in trajectory order."""


class DatasetError(DexonomyError):
    """A dataset folder or shard is unreadable, inconsistent, or used the wrong way."""


@dataclass(frozen=True, order=True)
class UnitKey:
    """One unit of work of a run: the attempts made for one object-scale in one epoch.

    Attributes:
        object_id: prepared object id.
        scale: metres per normalised unit (rounded to 1e-9 so that keys compare exactly).
        epoch: the epoch (0, 1, ...).
        attempt: the orchestrator's index of the unit within the (object, scale, epoch),
            e.g. a batch index or an attempt index; 0 when an epoch is one unit.
    """

    object_id: str
    scale: float
    epoch: int = 0
    attempt: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "object_id", str(self.object_id))
        object.__setattr__(self, "scale", round(float(self.scale), 9))
        object.__setattr__(self, "epoch", int(self.epoch))
        object.__setattr__(self, "attempt", int(self.attempt))
        if not self.object_id:
            raise DatasetError("a unit key has an empty object id", "pass the prepared object's id")
        if not math.isfinite(self.scale) or self.scale <= 0:
            raise DatasetError(f"unit {self.object_id!r} has scale {self.scale}", "use a positive scale")

    def to_list(self) -> list[Any]:
        """``[object_id, scale, epoch, attempt]`` (the manifest's form)."""
        return [self.object_id, self.scale, self.epoch, self.attempt]

    @classmethod
    def from_list(cls, value: Sequence[Any]) -> UnitKey:
        return cls(str(value[0]), float(value[1]), int(value[2]), int(value[3]))

    @property
    def object_scale(self) -> tuple[str, float]:
        """``(object_id, scale)``: one "object" of OSR."""
        return (self.object_id, self.scale)


# ---------------------------------------------------------------------- the column table


def _from_records() -> dict[str, tuple[str, str, str]]:
    """The columns that hold a record field, their meaning read from the record's own docs."""
    from dexonomy_core.records.base import field_docs
    from dexonomy_core.records.grasp import Grasp, HandPose, MeasuredContact, StageVerdict, ValidationResult

    def docs(cls: type) -> dict[str, str]:  # the table has dtype and shape columns of its own
        return {k: re.sub(r"^\([^)]*\) \w+, ", "", v).rstrip(".") for k, v in field_docs(cls).items()}

    grasp, pose, contact = docs(Grasp), docs(HandPose), docs(MeasuredContact)
    verdict, validation = docs(StageVerdict), docs(ValidationResult)
    out: dict[str, tuple[str, str, str]] = {
        "id": ("str", "(N,)", grasp["id"]),
        "hand": ("str", "(N,)", grasp["hand"]),
        "object_id": ("str", "(N,)", grasp["object_id"]),
        "object_scale": ("float64", "(N,)", grasp["object_scale"]),
        "T_world_obj": ("float64", "(N, 7)", grasp["T_world_obj"]),
        "template": ("str", "(N,)", grasp["template"]),
        "grasp_type": ("str", "(N,)", grasp["grasp_type"]),
        "n_evo": ("int64", "(N,)", grasp["n_evo"]),
        "has_joint_names": ("bool", "(N,)", "the record names the joints (False before refinement)"),
    }
    for label in POSE_LABELS:
        out[f"{label}.present"] = ("bool", "(N,)", f"the record has a {label} pose")
        out[f"{label}.root_pose"] = ("float64", "(N, 7)", f"{label}: {pose['root_pose']}; NaN if absent")
        out[f"{label}.qpos"] = ("float64", "(N, n)", f"{label}: {pose['qpos']}; NaN if absent")
    out["contact.offset"] = ("int64", "(N + 1,)", "record i's contacts are rows offset[i]:offset[i+1]")
    for name, dtype, shape in (
        ("link", "str", "(M,)"),
        ("point_link", "float64", "(M, 3)"),
        ("normal_link", "float64", "(M, 3)"),
        ("point_obj", "float64", "(M, 3)"),
        ("distance", "float64", "(M,)"),
        ("normal_force", "float64", "(M,)"),
    ):
        out[f"contact.{name}"] = (dtype, shape, contact[name])
    out["verdict.offset"] = (
        "int64",
        "(N + 1,)",
        "record i's verdicts are rows offset[i]:offset[i+1], pipeline order",
    )
    for name, dtype in (
        ("stage", "str"),
        ("name", "str"),
        ("passed", "bool"),
        ("reason", "str"),
        ("filter", "str"),
    ):
        out[f"verdict.{name}"] = (dtype, "(V,)", verdict[name])
    out["metrics"] = ("float64", "(N, K)", f"{grasp['metrics']}; NaN if absent")
    out["metrics_present"] = ("bool", "(N, K)", "the record has this metric")
    out["validation.present"] = ("bool", "(N,)", "the attempt reached validation")
    for name, dtype, shape in (
        ("id", "str", "(N,)"),
        ("success", "bool", "(N,)"),
        ("displacement", "float64", "(N, 6)"),
        ("rotation", "float64", "(N, 6)"),
        ("reason", "str", "(N,)"),
        ("friction", "str", "(N,)"),
        ("penetration", "float64", "(N,)"),
        ("sim_steps", "int64", "(N,)"),
        ("seconds", "float64", "(N,)"),
    ):
        out[f"validation.{name}"] = (dtype, shape, validation[name])
    out["success"] = ("bool", "(N,)", "Grasp.success: validated and no stage dropped it")
    out["failed_stage"] = ("str", "(N,)", "kind of the first verdict that did not pass ('' if none)")
    return out


COLUMNS: dict[str, tuple[str, str, str]] = {
    # name: (dtype, shape, meaning)
    "joint_names": ("str", "(n,)", "the hand's joint names, MuJoCo order: the order of every qpos column"),
    "metric_names": ("str", "(K,)", "names of the metrics columns"),
    "unit.object_id": ("str", "(U,)", "unit key: prepared object id"),
    "unit.scale": ("float64", "(U,)", "unit key: object scale, metres per normalised unit"),
    "unit.epoch": ("int64", "(U,)", "unit key: epoch"),
    "unit.attempt": ("int64", "(U,)", "unit key: the orchestrator's attempt / batch index"),
    "unit.stats": (
        "str",
        "(U,)",
        "JSON object: stage_counts... of the unit (its timings are in the manifest: unit_timings)",
    ),
    "unit.templates": ("str", "(U,)", "JSON list of GraspTemplate dicts evolved in the unit"),
    "unit": ("int64", "(N,)", "row of the unit table the record belongs to"),
    **_from_records(),
}
"""Every column of a shard: name -> (dtype, shape, meaning). Unit columns describe the unit table."""


def columns_markdown() -> str:
    """:data:`COLUMNS` as the Markdown table of docs/dataset.md."""
    rows = ["| column | dtype | shape | meaning |", "| --- | --- | --- | --- |"]
    rows += [f"| `{n}` | {d} | `{s}` | {m.replace('|', '/')} |" for n, (d, s, m) in COLUMNS.items()]
    return "\n".join(rows)


_RECORD_AXIS_COLUMNS = tuple(
    n for n, (_d, shape, _m) in COLUMNS.items() if shape.startswith("(N,") or shape == "(N, K)"
)
"""Columns with one row per record (concatenated across shards by the reader)."""


def _str_array(values: Sequence[str]) -> np.ndarray:
    return np.array(list(values), dtype=np.str_) if len(values) else np.zeros(0, dtype="<U1")


def _json(value: Any) -> str:
    return json.dumps(value, allow_nan=True, sort_keys=True, separators=(",", ":"))


TIMING_STATS = ("seconds_by_stage", "peak_rss_mb")
"""Unit stats that differ from run to run: kept in the manifest (``unit_timings``), not in the
shard, so that the same seed writes the same shard bytes."""


@dataclass(frozen=True)
class UnitPayload:
    """One unit as stored: its key, its records and what else the orchestrator attached.

    Attributes:
        key: the unit key.
        grasps: one record per attempt (kept or dropped by any stage).
        stats: plain-JSON extras of the unit (``stage_counts``, ``seconds_by_stage``,
            ``peak_rss_mb``; see ``docs/dataset.md``).
        templates: templates evolved in the unit (``GraspTemplate.to_dict()`` form or records).
    """

    key: UnitKey
    grasps: tuple[Any, ...] = ()
    stats: Mapping[str, Any] | None = None
    templates: tuple[Any, ...] = ()


def encode_units(units: Sequence[UnitPayload]) -> dict[str, np.ndarray]:
    """The columns of one shard holding ``units`` (see :data:`COLUMNS`).

    Raises:
        DatasetError: records of the shard name different joints, or a pose without joints.
    """
    from dexonomy_core.records import Grasp

    grasps: list[Grasp] = []
    unit_of: list[int] = []
    for u_index, unit in enumerate(units):
        for g in unit.grasps:
            if not isinstance(g, Grasp):
                raise DatasetError(
                    f"unit {unit.key.to_list()} holds a {type(g).__name__}", "pass Grasp records"
                )
            grasps.append(g)
            unit_of.append(u_index)
    joint_sets = {g.joint_names for g in grasps if g.joint_names}
    if len(joint_sets) > 1:
        raise DatasetError(
            f"records of one shard name {len(joint_sets)} different joint lists", "write one hand per run"
        )
    joint_names = next(iter(joint_sets)) if joint_sets else ()
    n = len(joint_names)
    N = len(grasps)
    metric_names = sorted({k for g in grasps for k in (g.metrics or {})})
    K = len(metric_names)

    cols: dict[str, np.ndarray] = {
        "joint_names": _str_array(joint_names),
        "metric_names": _str_array(metric_names),
        "unit.object_id": _str_array([u.key.object_id for u in units]),
        "unit.scale": np.array([u.key.scale for u in units], dtype=np.float64),
        "unit.epoch": np.array([u.key.epoch for u in units], dtype=np.int64),
        "unit.attempt": np.array([u.key.attempt for u in units], dtype=np.int64),
        "unit.stats": _str_array(
            [_json({k: v for k, v in (u.stats or {}).items() if k not in TIMING_STATS}) for u in units]
        ),
        "unit.templates": _str_array(
            [_json([t.to_dict() if hasattr(t, "to_dict") else dict(t) for t in u.templates]) for u in units]
        ),
        "unit": np.array(unit_of, dtype=np.int64),
        "id": _str_array([g.id for g in grasps]),
        "hand": _str_array([g.hand for g in grasps]),
        "object_id": _str_array([g.object_id for g in grasps]),
        "object_scale": np.array([g.object_scale for g in grasps], dtype=np.float64),
        "T_world_obj": np.array([g.T_world_obj for g in grasps], dtype=np.float64).reshape(N, 7),
        "template": _str_array([g.template for g in grasps]),
        "grasp_type": _str_array([g.grasp_type for g in grasps]),
        "n_evo": np.array([g.n_evo for g in grasps], dtype=np.int64),
        "has_joint_names": np.array([bool(g.joint_names) for g in grasps], dtype=bool),
    }
    for label in POSE_LABELS:
        present = np.zeros(N, dtype=bool)
        root = np.full((N, 7), np.nan)
        qpos = np.full((N, n), np.nan)
        for i, g in enumerate(grasps):
            pose = getattr(g, label)
            if pose is None:
                continue
            if len(pose.qpos) != n or (n and not g.joint_names):
                raise DatasetError(
                    f"grasp {g.id!r}: {label} has {len(pose.qpos)} joints but the record names "
                    f"{len(g.joint_names)} (shard: {n})",
                    "give every pose one angle per joint name",
                )
            present[i] = True
            root[i] = pose.root_pose
            qpos[i] = pose.qpos
        cols[f"{label}.present"] = present
        cols[f"{label}.root_pose"] = root
        cols[f"{label}.qpos"] = qpos

    contacts = [c for g in grasps for c in g.contacts]
    cols["contact.offset"] = np.concatenate([[0], np.cumsum([len(g.contacts) for g in grasps])]).astype(
        np.int64
    )
    cols["contact.link"] = _str_array([c.link for c in contacts])
    for field_name in ("point_link", "normal_link", "point_obj"):
        cols[f"contact.{field_name}"] = np.array(
            [getattr(c, field_name) for c in contacts], dtype=np.float64
        ).reshape(-1, 3)
    cols["contact.distance"] = np.array([c.distance for c in contacts], dtype=np.float64)
    cols["contact.normal_force"] = np.array([c.normal_force for c in contacts], dtype=np.float64)

    verdicts = [v for g in grasps for v in g.verdicts]
    cols["verdict.offset"] = np.concatenate([[0], np.cumsum([len(g.verdicts) for g in grasps])]).astype(
        np.int64
    )
    cols["verdict.stage"] = _str_array([v.stage for v in verdicts])
    cols["verdict.name"] = _str_array([v.name for v in verdicts])
    cols["verdict.passed"] = np.array([v.passed for v in verdicts], dtype=bool)
    cols["verdict.reason"] = _str_array([v.reason for v in verdicts])
    cols["verdict.filter"] = _str_array([v.filter for v in verdicts])

    metrics = np.full((N, K), np.nan)
    present_m = np.zeros((N, K), dtype=bool)
    index = {k: j for j, k in enumerate(metric_names)}
    for i, g in enumerate(grasps):
        for k, v in (g.metrics or {}).items():
            metrics[i, index[k]] = v
            present_m[i, index[k]] = True
    cols["metrics"] = metrics
    cols["metrics_present"] = present_m

    vals = [g.validation for g in grasps]
    cols["validation.present"] = np.array([v is not None for v in vals], dtype=bool)
    cols["validation.id"] = _str_array([v.id if v is not None else "" for v in vals])
    cols["validation.success"] = np.array([bool(v is not None and v.success) for v in vals], dtype=bool)
    cols["validation.displacement"] = np.array(
        [v.displacement if v is not None else np.full(6, np.nan) for v in vals], dtype=np.float64
    ).reshape(N, 6)
    cols["validation.rotation"] = np.array(
        [v.rotation if v is not None else np.full(6, np.nan) for v in vals], dtype=np.float64
    ).reshape(N, 6)
    cols["validation.reason"] = _str_array([v.reason if v is not None else "" for v in vals])
    cols["validation.friction"] = _str_array([v.friction if v is not None else "" for v in vals])
    cols["validation.penetration"] = np.array(
        [v.penetration if v is not None else np.nan for v in vals], dtype=np.float64
    )
    cols["validation.sim_steps"] = np.array(
        [v.sim_steps if v is not None else 0 for v in vals], dtype=np.int64
    )
    cols["validation.seconds"] = np.array(
        [v.seconds if v is not None else np.nan for v in vals], dtype=np.float64
    )
    cols["success"] = np.array([g.success for g in grasps], dtype=bool)
    cols["failed_stage"] = _str_array(
        [fs.stage if (fs := g.failed_stage) is not None else "" for g in grasps]
    )
    missing = set(COLUMNS) - set(cols)
    assert not missing, f"encode_units forgot columns {sorted(missing)}"
    return cols


def check_columns(cols: Mapping[str, np.ndarray], where: str) -> None:
    """Raise DatasetError unless ``cols`` has every column of :data:`COLUMNS` with consistent lengths."""
    missing = sorted(set(COLUMNS) - set(cols))
    if missing:
        raise DatasetError(
            f"{where}: columns missing: {', '.join(missing[:5])}",
            f"the shard is not schema version {SCHEMA_VERSION}; rewrite it",
        )
    N = len(cols["id"])
    for name in _RECORD_AXIS_COLUMNS:
        if len(cols[name]) != N:
            raise DatasetError(
                f"{where}: column {name} has {len(cols[name])} rows, expected {N}", "rewrite it"
            )
    for part in ("contact", "verdict"):
        off = cols[f"{part}.offset"]
        if (
            len(off) != N + 1
            or off[0] != 0
            or off[-1] != len(cols[f"{part}.stage" if part == "verdict" else "contact.link"])
        ):
            raise DatasetError(f"{where}: {part}.offset is inconsistent", "rewrite the shard")


def decode_grasps(cols: Mapping[str, np.ndarray], rows: Sequence[int] | None = None) -> list[Any]:
    """Rebuild :class:`~dexonomy_core.records.Grasp` records from columns (all rows, or ``rows``)."""
    from dexonomy_core.records import Grasp, HandPose, MeasuredContact, StageVerdict, ValidationResult

    joint_names = tuple(str(s) for s in cols["joint_names"])
    metric_names = [str(s) for s in cols["metric_names"]]
    N = len(cols["id"])
    out = []
    c_off, v_off = cols["contact.offset"], cols["verdict.offset"]
    for i in range(N) if rows is None else rows:
        poses: dict[str, HandPose | None] = {}
        for label in POSE_LABELS:
            poses[label] = (
                HandPose(root_pose=cols[f"{label}.root_pose"][i], qpos=cols[f"{label}.qpos"][i])
                if cols[f"{label}.present"][i]
                else None
            )
        contacts = tuple(
            MeasuredContact(
                link=str(cols["contact.link"][j]),
                point_link=cols["contact.point_link"][j],
                normal_link=cols["contact.normal_link"][j],
                point_obj=cols["contact.point_obj"][j],
                distance=float(cols["contact.distance"][j]),
                normal_force=float(cols["contact.normal_force"][j]),
            )
            for j in range(c_off[i], c_off[i + 1])
        )
        verdicts = tuple(
            StageVerdict(
                stage=str(cols["verdict.stage"][j]),
                name=str(cols["verdict.name"][j]),
                passed=bool(cols["verdict.passed"][j]),
                reason=str(cols["verdict.reason"][j]),
                filter=str(cols["verdict.filter"][j]),
            )
            for j in range(v_off[i], v_off[i + 1])
        )
        metrics = {
            metric_names[k]: float(cols["metrics"][i, k])
            for k in range(len(metric_names))
            if cols["metrics_present"][i, k]
        }
        validation = None
        if cols["validation.present"][i]:
            validation = ValidationResult(
                id=str(cols["validation.id"][i]),
                success=bool(cols["validation.success"][i]),
                displacement=cols["validation.displacement"][i],
                rotation=cols["validation.rotation"][i],
                reason=str(cols["validation.reason"][i]),
                friction=str(cols["validation.friction"][i]),
                penetration=float(cols["validation.penetration"][i]),
                sim_steps=int(cols["validation.sim_steps"][i]),
                seconds=float(cols["validation.seconds"][i]),
            )
        out.append(
            Grasp(
                id=str(cols["id"][i]),
                hand=str(cols["hand"][i]),
                object_id=str(cols["object_id"][i]),
                object_scale=float(cols["object_scale"][i]),
                T_world_obj=cols["T_world_obj"][i],
                template=str(cols["template"][i]),
                grasp_type=str(cols["grasp_type"][i]),
                n_evo=int(cols["n_evo"][i]),
                joint_names=joint_names if cols["has_joint_names"][i] else (),
                contacts=contacts,
                metrics=metrics,
                verdicts=verdicts,
                validation=validation,
                **poses,
            )
        )
    return out
