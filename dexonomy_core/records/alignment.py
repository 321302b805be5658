"""Records of the global-alignment stage: its request, its array batch and one candidate.

The alignment stage works on ~100k samples at once, so its output is an *array batch*: one row
per sample, every sample that was ever drawn (kept or not), with the filter that removed it.
Frames: the hand sits at its template joints with its root body at the identity; object poses
are ``T_hand_obj``, the object frame expressed in the hand root frame.
"""

# ruff: noqa: RUF009  (array()/record() are dataclass field factories, like dataclasses.field)

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from dexonomy_core.records.attempt import Attempt
from dexonomy_core.records.base import Record, RecordError, array, record, records
from dexonomy_core.records.objects import PreparedObject
from dexonomy_core.records.template import GraspTemplate
from dexonomy_core.so3 import IDENTITY_POSE, pose_multiply

KEPT = -1
"""Value of :attr:`AlignmentBatch.rejected_by` for a sample that passed every filter."""


@dataclass(frozen=True, eq=False)
class SurfaceFocus(Record):
    """A region of an object's surface the alignment samples its contact points from.

    Attributes:
        point: (3,) the region's centre in the prepared object's normalised frame (that of
            ``mesh/simplified.obj``: metres divided by the object's scale).
        radius: the region's radius in the same units.
    """

    point: np.ndarray = array(np.float64, (3,), doc="normalised object frame")
    radius: float = 0.1

    def __post_init__(self) -> None:
        super().__post_init__()
        if not (np.isfinite(self.point).all() and np.isfinite(self.radius) and self.radius > 0):
            raise RecordError(
                f"surface focus at {self.point.tolist()} with radius {self.radius} is not a region",
                "give a finite point and a positive radius",
            )


@dataclass(frozen=True, eq=False)
class AlignmentRequest(Record):
    """What an alignment stage is asked to do: sample object poses against templates.

    Attributes:
        batch_id: id of this request, unique in a run (``"e0"`` for epoch 0); candidate ids are
            ``f"{batch_id}:{sample_id}"``.
        hand: hand name.
        templates: the templates to sample from (all of ``hand``).
        objects: the prepared objects.
        scales: object scales (metres per normalised unit) to try; every object is tried at each.
        samples: initial samples per object-scale.
        seed: seed of the request's random draws (a run derives one per unit; the stage's own
            ``config.seed`` is added to it).
        focus: sample the object's surface only within this region (one object only), or
            everywhere (None).
    """

    batch_id: str
    hand: str
    templates: tuple[GraspTemplate, ...] = records(GraspTemplate)
    objects: tuple[PreparedObject, ...] = records(PreparedObject)
    scales: tuple[float, ...] = (0.1,)
    samples: int = 1024
    seed: int = 0
    focus: SurfaceFocus | None = record(SurfaceFocus, optional=True)

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "scales", tuple(float(s) for s in self.scales))
        if self.focus is not None and len(self.objects) != 1:
            raise RecordError(
                f"a surface focus needs one object, the request has {len(self.objects)}",
                "ask for one object per focused request",
            )
        wrong = sorted({t.name for t in self.templates if t.hand != self.hand})
        if wrong:
            raise RecordError(
                f"templates {', '.join(wrong)} are not for hand {self.hand!r}", "pass its own templates"
            )

    @property
    def object_scales(self) -> int:
        """Number of (object, scale) pairs."""
        return len(self.objects) * len(self.scales)


@dataclass(frozen=True, eq=False)
class AlignmentCandidate(Attempt):
    """One object pose handed on by the alignment stage (one *attempt* in the paper's sense);
    its :class:`Attempt` fields say which.

    Attributes:
        T_hand_obj: (7,) float64, object pose in the hand root frame (position m, quat w,x,y,z).
        energy: the alignment energy at the end of optimisation (sum over contacts; see the
            stage's config for k_p, k_n).
        values: other per-sample diagnostics (name -> value, SI units in the name:
            ``"max_contact_distance_m"``, ``"quality"``).
    """

    T_hand_obj: np.ndarray = array(np.float64, (7,), doc="object pose in the hand root frame, m + quat wxyz")
    energy: float = float("nan")
    values: dict[str, float] | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "values", {k: float(v) for k, v in (self.values or {}).items()})

    def T_world_obj(self, T_world_hand: np.ndarray = IDENTITY_POSE) -> np.ndarray:
        """(7,) object pose in the world, given the hand root pose in the world."""
        return pose_multiply(T_world_hand, self.T_hand_obj)


def _names_tuple(value: Sequence[str]) -> tuple[str, ...]:
    return tuple(str(v) for v in value)


@dataclass(frozen=True, eq=False)
class AlignmentBatch(Record):
    """Every sample of an alignment run as arrays (N rows), with the filter that removed each.

    Attributes:
        batch_id: the request's id; a sample's candidate id is ``f"{batch_id}:{sample_id}"``.
        hand: hand name.
        object_ids: ids of the objects; ``object_index`` indexes this.
        template_names: names of the templates; ``template_index`` indexes this.
        template_types: grasp-type slug of each template (same length as ``template_names``).
        filter_names: post-filters in the order they ran (``"pose"``, ``"energy"``...).
        filter_reasons: one human-readable criterion per filter, said as what failed
            (``"a contact is farther than 2 cm or 30° from the object"``).
        sample_id: (N,) int64, unique within the batch, kept through every subset.
        object_index: (N,) int32 into ``object_ids``.
        template_index: (N,) int32 into ``template_names``.
        scale: (N,) float64, metres per normalised unit.
        T_hand_obj: (N, 7) float64, object pose in the hand root frame (m, quat w,x,y,z).
        energy: (N,) float64, final alignment energy (NaN where not computed).
        rejected_by: (N,) int16, index into ``filter_names`` of the filter that removed the
            sample, or ``KEPT`` (-1).
        values: extra per-sample diagnostics, name -> (N,) float64 (NaN where not computed).
    """

    batch_id: str
    hand: str
    object_ids: tuple[str, ...]
    template_names: tuple[str, ...]
    template_types: tuple[str, ...]
    filter_names: tuple[str, ...]
    filter_reasons: tuple[str, ...]
    sample_id: np.ndarray = array(np.int64, ("N",))
    object_index: np.ndarray = array(np.int32, ("N",))
    template_index: np.ndarray = array(np.int32, ("N",))
    scale: np.ndarray = array(np.float64, ("N",), doc="metres per normalised unit")
    T_hand_obj: np.ndarray = array(np.float64, ("N", 7), doc="object pose in the hand root frame")
    energy: np.ndarray = array(np.float64, ("N",))
    rejected_by: np.ndarray = array(np.int16, ("N",), doc="filter index, -1 = kept")
    values: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("object_ids", "template_names", "template_types", "filter_names", "filter_reasons"):
            object.__setattr__(self, name, _names_tuple(getattr(self, name)))
        n = len(self.sample_id)
        vals = {}
        for key, v in self.values.items():
            arr = np.array(v, dtype=np.float64)
            if arr.shape != (n,):
                raise RecordError(
                    f"AlignmentBatch.values[{key!r}] has shape {arr.shape}, expected ({n},)",
                    "one value per sample",
                )
            arr.setflags(write=False)
            vals[str(key)] = arr
        object.__setattr__(self, "values", vals)
        if len(self.template_types) != len(self.template_names):
            raise RecordError(
                "AlignmentBatch.template_types and template_names differ in length", "one type per template"
            )
        if len(self.filter_reasons) != len(self.filter_names):
            raise RecordError(
                "AlignmentBatch.filter_reasons and filter_names differ in length", "one reason per filter"
            )
        if len(np.unique(self.sample_id)) != n:
            raise RecordError("AlignmentBatch.sample_id has duplicates", "give every sample its own id")
        if n and (self.rejected_by.min() < KEPT or self.rejected_by.max() >= len(self.filter_names)):
            raise RecordError(
                "AlignmentBatch.rejected_by indexes no filter", f"use -1 or 0..{len(self.filter_names) - 1}"
            )
        for label, index, names in (
            ("object_index", self.object_index, self.object_ids),
            ("template_index", self.template_index, self.template_names),
        ):
            if n and (index.min() < 0 or index.max() >= len(names)):
                raise RecordError(
                    f"AlignmentBatch.{label} is out of range", f"index into its {len(names)} names"
                )

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> AlignmentBatch:
        data = dict(data)
        data["values"] = {k: np.asarray(v, dtype=np.float64) for k, v in (data.get("values") or {}).items()}
        return super().from_dict(data)

    def __len__(self) -> int:
        return len(self.sample_id)

    # ------------------------------------------------------------------ ids, masks and counts

    def ids(self) -> list[str]:
        """Candidate ids of every row (``f"{batch_id}:{sample_id}"``)."""
        return [f"{self.batch_id}:{int(s)}" for s in self.sample_id]

    @property
    def kept_mask(self) -> np.ndarray:
        """(N,) bool: the samples that passed every filter."""
        return self.rejected_by == KEPT

    def removed_mask(self, filter_name: str) -> np.ndarray:
        """(N,) bool: the samples removed by ``filter_name``."""
        if filter_name not in self.filter_names:
            raise RecordError(
                f"no filter {filter_name!r} in this batch", f"filters: {', '.join(self.filter_names)}"
            )
        return self.rejected_by == self.filter_names.index(filter_name)

    def filter_counts(self) -> dict[str, int]:
        """Filter name -> number of samples it removed, in filter order."""
        counts = np.bincount(
            self.rejected_by[self.rejected_by >= 0].astype(np.int64), minlength=len(self.filter_names)
        )
        return {name: int(c) for name, c in zip(self.filter_names, counts, strict=True)}

    def reason_of(self, i: int) -> str:
        """Human-readable reason row ``i`` was removed (``""`` if kept)."""
        k = int(self.rejected_by[i])
        return "" if k == KEPT else f"{self.filter_names[k]}: {self.filter_reasons[k]}"

    # ------------------------------------------------------------------ subsets and candidates

    def subset(self, index: np.ndarray) -> AlignmentBatch:
        """The rows selected by a boolean mask or an integer index (ids preserved)."""
        return self.replace(
            sample_id=self.sample_id[index],
            object_index=self.object_index[index],
            template_index=self.template_index[index],
            scale=self.scale[index],
            T_hand_obj=self.T_hand_obj[index],
            energy=self.energy[index],
            rejected_by=self.rejected_by[index],
            values={k: v[index] for k, v in self.values.items()},
        )

    def kept(self) -> AlignmentBatch:
        """The samples that passed every filter."""
        return self.subset(self.kept_mask)

    # ------------------------------------------------------------------ file

    _NPZ_ARRAYS: ClassVar[tuple[str, ...]] = (
        "sample_id",
        "object_index",
        "template_index",
        "scale",
        "T_hand_obj",
        "energy",
        "rejected_by",
    )

    def save_npz(self, path: str | Path) -> Path:
        """Write the batch to one ``.npz``: its arrays by field name, each of ``values`` as
        ``value.<name>``, the names and reasons as JSON under ``meta``."""
        import json

        meta = {
            k: getattr(self, k)
            for k in (
                "batch_id",
                "hand",
                "object_ids",
                "template_names",
                "template_types",
                "filter_names",
                "filter_reasons",
            )
        }
        arrays = {k: getattr(self, k) for k in self._NPZ_ARRAYS}
        arrays.update({f"value.{k}": v for k, v in self.values.items()})
        path = Path(path)
        np.savez_compressed(path, meta=np.array(json.dumps(meta)), **arrays)
        return path

    @classmethod
    def load_npz(cls, path: str | Path) -> AlignmentBatch:
        """Read a batch written by :meth:`save_npz`."""
        import json

        with np.load(Path(path)) as data:
            meta = json.loads(str(data["meta"]))
            arrays = {k: data[k] for k in cls._NPZ_ARRAYS}
            values = {k.split(".", 1)[1]: data[k] for k in data.files if k.startswith("value.")}
        return cls(**meta, **arrays, values=values)

    def candidate(self, i: int) -> AlignmentCandidate:
        """Row ``i`` as a candidate record."""
        t = int(self.template_index[i])
        return AlignmentCandidate(
            id=f"{self.batch_id}:{int(self.sample_id[i])}",
            hand=self.hand,
            object_id=self.object_ids[int(self.object_index[i])],
            object_scale=float(self.scale[i]),
            template=self.template_names[t],
            grasp_type=self.template_types[t],
            T_hand_obj=self.T_hand_obj[i],
            energy=float(self.energy[i]),
            values={k: float(v[i]) for k, v in self.values.items()},
        )

    def candidates(self) -> list[AlignmentCandidate]:
        """Every kept sample as a candidate (the per-item input of refinement)."""
        return [self.candidate(int(i)) for i in np.flatnonzero(self.kept_mask)]
