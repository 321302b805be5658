"""Plain-array inputs and outputs of the alignment stage (numpy only, no heavy imports).

Frames: the hand is fixed with its root at the origin of the *root frame*; the object pose is
``T_root_obj``, i.e. ``p_root = obj_pos + scale · R(obj_quat) · x_obj`` where ``x_obj`` is in the
normalised object frame (AABB centred at the origin, AABB diagonal 2) and ``scale`` (metres) is
half the object's diagonal. Quaternions are w, x, y, z.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.errors import StageError


def _as(a: Any, shape_tail: tuple[int, ...], name: str, owner: str, dtype: Any = np.float64) -> np.ndarray:
    arr = np.asarray(a, dtype=dtype)
    if arr.ndim != 1 + len(shape_tail) or tuple(arr.shape[1:]) != shape_tail:
        tail = ",".join(str(s) for s in shape_tail)
        raise StageError(f"{owner}: {name} has shape {arr.shape}", f"give an (n,{tail}) array")
    if not np.all(np.isfinite(arr)):
        raise StageError(f"{owner}: {name} contains NaN or inf", "fix the input arrays")
    return arr


@dataclass
class TemplateArrays:
    """One grasp template at its joint configuration, in the hand root frame.

    Attributes:
        name: template name (file stem).
        points: (m, 3) float64, metres, root frame: hand contact points.
        normals: (m, 3) float64, unit, root frame: contact normals pointing out of the hand.
        segments: (S, 2, 3) float64, metres, root frame: collision-skeleton segments (S may be 0).
        palm_normal: (3,) unit, root frame: direction out of the palm toward a held object.
        palm_origin: (3,) metres, root frame: reference point of the palm-side test.
        required_groups: indices of contacts per required group (finger / palm); carried through
            for later stages, not used by the alignment filters.
        contact_links: link name per contact (optional, carried through).
        weights: (m,) float64 > 0: each contact's weight in the alignment energy (default 1).
    """

    name: str
    points: np.ndarray
    normals: np.ndarray
    segments: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 3)))
    palm_normal: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    palm_origin: np.ndarray = field(default_factory=lambda: np.zeros(3))
    required_groups: list[list[int]] = field(default_factory=list)
    contact_links: list[str] = field(default_factory=list)
    weights: np.ndarray | None = None

    def __post_init__(self) -> None:
        owner = f"template {self.name!r}"
        self.points = _as(self.points, (3,), "points", owner)
        self.normals = _as(self.normals, (3,), "normals", owner)
        w = np.ones(len(self.points)) if self.weights is None else np.asarray(self.weights, dtype=np.float64)
        if w.shape != (len(self.points),) or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise StageError(
                f"{owner}: weights must be {len(self.points)} finite values > 0, got shape {w.shape}",
                "give one weight per contact",
            )
        self.weights = w
        if len(self.points) == 0 or len(self.points) != len(self.normals):
            raise StageError(
                f"{owner}: needs m >= 1 contacts with one normal each", "give (m,3) points and normals"
            )
        norms = np.linalg.norm(self.normals, axis=1)
        if np.any(norms < 1e-9):
            raise StageError(
                f"{owner}: a contact normal has zero length", "give unit normals out of the hand"
            )
        self.normals = self.normals / norms[:, None]
        self.segments = np.asarray(self.segments, dtype=np.float64).reshape(-1, 2, 3)
        if not np.all(np.isfinite(self.segments)):
            raise StageError(f"{owner}: segments contain NaN or inf", "fix the skeleton")
        self.palm_normal = np.asarray(self.palm_normal, dtype=np.float64).reshape(3)
        self.palm_normal = self.palm_normal / max(float(np.linalg.norm(self.palm_normal)), 1e-12)
        self.palm_origin = np.asarray(self.palm_origin, dtype=np.float64).reshape(3)

    @property
    def n_contacts(self) -> int:
        return len(self.points)


@dataclass
class ObjectArrays:
    """One object's query surface in its normalised frame.

    Attributes:
        name: object id.
        vertices: (V, 3) float64, normalised units (AABB centred at 0, diagonal 2).
        faces: (F, 3) int, counter-clockwise seen from outside (outward normals).
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray

    def __post_init__(self) -> None:
        owner = f"object {self.name!r}"
        self.vertices = _as(self.vertices, (3,), "vertices", owner)
        self.faces = _as(self.faces, (3,), "faces", owner, dtype=np.int64)
        if len(self.faces) == 0:
            raise StageError(f"{owner}: has no faces", "give a closed triangle surface")
        if self.faces.min() < 0 or self.faces.max() >= len(self.vertices):
            raise StageError(f"{owner}: face indices out of range", "fix the faces array")


@dataclass
class AlignmentInputs:
    """Everything one alignment run needs.

    Attributes:
        templates: candidate templates (sampled uniformly).
        objects: candidate objects.
        scales: object scales to draw from, metres (half the object diagonal).
        samples: initial samples *per object and scale* when ``stratified`` (the CLI's
            ``--samples``), else the total number with object and scale drawn at random.
        seed: seed of every random draw.
        stratified: see ``samples``.
        focus: (centre (3,), radius) in the normalised object frame: surface points are drawn
            only within it (one object only); None: anywhere.
    """

    templates: Sequence[TemplateArrays]
    objects: Sequence[ObjectArrays]
    scales: Sequence[float]
    samples: int
    seed: int = 0
    stratified: bool = True
    focus: tuple[np.ndarray, float] | None = None

    def __post_init__(self) -> None:
        if not self.templates:
            raise StageError("alignment needs at least one template", "pass templates")
        if not self.objects:
            raise StageError("alignment needs at least one object", "pass objects")
        if not self.scales or min(self.scales) <= 0:
            raise StageError(
                f"alignment scales {list(self.scales)!r} must be positive", "give scales in metres"
            )
        if self.samples < 1:
            raise StageError(f"alignment samples={self.samples} must be >= 1", "give a positive count")

    @property
    def total_samples(self) -> int:
        if self.stratified:
            return self.samples * len(self.objects) * len(self.scales)
        return self.samples


@dataclass
class Candidates:
    """Aligned object poses that passed every filter (K of them, best energy first per group).

    Attributes:
        sample_index: (K,) int, index of the initial sample.
        template_index: (K,) int into ``AlignmentInputs.templates``.
        object_index: (K,) int into ``AlignmentInputs.objects``.
        scale: (K,) float64, metres (half diagonal).
        obj_quat: (K, 4) float64, w,x,y,z: rotation of T_root_obj.
        obj_pos: (K, 3) float64, metres: translation of T_root_obj.
        energy: (K,) float64: L summed over contacts (k_p in 1/m²).
        max_contact_dist: (K,) float64, metres: worst contact distance.
        max_contact_angle_deg: (K,) float64, degrees: worst normal mismatch.
        contact_points_obj: (K, M, 3) float64, metres, object frame (scaled, centred on the
            object's AABB centre): nearest object points; rows past the template's m are 0.
        contact_normals_obj: (K, M, 3) float64, object frame: inward object normals there.
        n_contacts: (K,) int: valid rows of the two arrays above.
        quality: (K,) float64: QP residual e, NaN when the quality filter did not run.
    """

    sample_index: np.ndarray
    template_index: np.ndarray
    object_index: np.ndarray
    scale: np.ndarray
    obj_quat: np.ndarray
    obj_pos: np.ndarray
    energy: np.ndarray
    max_contact_dist: np.ndarray
    max_contact_angle_deg: np.ndarray
    contact_points_obj: np.ndarray
    contact_normals_obj: np.ndarray
    n_contacts: np.ndarray
    quality: np.ndarray

    def __len__(self) -> int:
        return len(self.sample_index)

    def take(self, idx: np.ndarray) -> Candidates:
        """The candidates at the given (K',) indices, in that order."""
        return Candidates(**{k: v[idx] for k, v in self.__dict__.items()})

    def save_npz(self, path: str | Path) -> Path:
        """Write every array to one ``.npz`` (the documented candidates file)."""
        path = Path(path)
        np.savez_compressed(path, **self.__dict__)
        return path

    @classmethod
    def load_npz(cls, path: str | Path) -> Candidates:
        with np.load(path) as data:
            return cls(**{k: data[k] for k in data.files})


@dataclass
class AlignmentResult:
    """Outcome of one run.

    Attributes:
        candidates: the kept poses.
        samples: number of initial samples.
        removed_by: filter name -> number it removed, in filter order.
        skipped_filters: names of filters that did not run (e.g. quality without a solver).
        timings: phase name -> seconds (``kernel_load``: Warp compile or cache load, not part of
            ``total``; ``sampling``, ``optimisation``, one per filter, ``total``).
        device: Warp device the run used.
        seed: the run's seed.
        config: the :class:`AlignConfig` as a dict.
        template_names, object_names: names by index.
        removed_at: (N,) int8 per initial sample: index into ``FILTERS`` of the filter that
            removed it, −1 if kept.
        sample_object_index, sample_template_index: (N,) int per initial sample.
    """

    candidates: Candidates
    samples: int
    removed_by: dict[str, int]
    skipped_filters: list[str]
    timings: dict[str, float]
    device: str
    seed: int
    config: dict[str, Any]
    template_names: list[str]
    object_names: list[str]
    removed_at: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int8))
    sample_object_index: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    sample_template_index: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    @property
    def kept(self) -> int:
        return len(self.candidates)

    def pass_rates(self, filters: Sequence[str], by: str | None = None) -> dict[str, dict[str, float]]:
        """Fraction of the samples that reach each filter and pass it.

        Args:
            filters: filter names in order (``stage.FILTERS``).
            by: None for all samples, ``"object"`` or ``"template"`` for one row per name.

        Returns:
            row name (``"all"`` or the object / template name) -> filter name -> passed / reached
            (NaN where no sample reached it), plus ``"samples"`` and ``"kept"``.
        """
        if by is None:
            groups = {"all": np.ones(len(self.removed_at), dtype=bool)}
        else:
            idx, names = (
                (self.sample_object_index, self.object_names)
                if by == "object"
                else (self.sample_template_index, self.template_names)
            )
            groups = {name: idx == k for k, name in enumerate(names)}
        out: dict[str, dict[str, float]] = {}
        for name, sel in groups.items():
            at = self.removed_at[sel]
            row: dict[str, float] = {"samples": float(sel.sum()), "kept": float((at == -1).sum())}
            for k, f in enumerate(filters):
                reached = int(((at == -1) | (at >= k)).sum())
                row[f] = float((reached - (at == k).sum()) / reached) if reached else float("nan")
            out[name] = row
        return out

    def summary(self) -> dict[str, Any]:
        """The ``summary.json`` content (issue 4's required keys and a few more)."""
        total = self.timings.get("total", float("nan"))
        return {
            "samples": self.samples,
            "kept": self.kept,
            "removed_by": dict(self.removed_by),
            "skipped_filters": list(self.skipped_filters),
            "seconds_total": total,
            "samples_per_second": self.samples / total if total > 0 else float("nan"),
            "timings": dict(self.timings),
            "device": self.device,
            "seed": self.seed,
            "config": self.config,
            "templates": self.template_names,
            "objects": self.object_names,
        }

    def save(self, out_dir: str | Path) -> dict[str, Path]:
        """Write ``candidates.npz`` and ``summary.json`` into ``out_dir`` (created)."""
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        cand = self.candidates.save_npz(out / "candidates.npz")
        summ = out / "summary.json"
        summ.write_text(json.dumps(self.summary(), indent=2) + "\n")
        return {"candidates": cand, "summary": summ}
