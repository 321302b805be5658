"""Targeted synthesis: validated grasps of one type whose contact lies at a clicked point.

The method of ``synth`` on one object-scale, with the alignment's contact points drawn only
near the click (:class:`~dexonomy_core.records.SurfaceFocus`) and the candidates whose
template contacts lie nearest it refined and validated, in small rounds until enough grasps
hold or the time budget is spent. A :class:`GraspAtSession` keeps the hand, its
template library and the stages (compiled kernels, worker processes) between calls, as an
annotation UI does::

    with GraspAtSession("allegro", "objs") as session:
        found = session.grasp_at("mug", point=(0.0, 0.9, 0.1), grasp_type="fingertip", scale=0.1)
        best = found.grasps[0]  # a validated Grasp record, nearest contact first

Frames and units: ``point`` is in the prepared object's normalised frame (that of its
``mesh/simplified.obj``, metres divided by ``scale``); ``radius_m``, distances and the grasp
records are in metres.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.errors import ConfigError

DEFAULT_RADIUS_M = 0.01
"""Metres around the click the alignment draws its contact points from."""
MAX_SAMPLES = 4096
"""Most alignment samples of a round: a round whose alignment keeps nothing doubles the next."""


@dataclass
class GraspAtResult:
    """What one call found.

    Attributes:
        grasps: the validated grasps, nearest contact to the click first (at most ``count``).
        attempts: every attempt's record (failed ones with their reasons), for a dataset.
        distances_m: per grasp of ``grasps``, its nearest contact's distance to the click.
        seconds_to_first: from the call to the end of the round that validated the first grasp
            (None: none held).
        seconds: the whole call.
        rounds: alignment rounds run.
    """

    grasps: list[Any] = field(default_factory=list)
    attempts: list[Any] = field(default_factory=list)
    distances_m: list[float] = field(default_factory=list)
    seconds_to_first: float | None = None
    seconds: float = 0.0
    rounds: int = 0


def nearest_contact_m(grasp: Any, point_m: np.ndarray) -> float:
    """Distance (m) from ``point_m`` (object frame, metres) to the grasp's nearest contact
    point on the object; inf without contacts."""
    pts = [np.asarray(c.point_obj) for c in grasp.contacts]
    return float(min(np.linalg.norm(p - point_m) for p in pts)) if pts else float("inf")


class GraspAtSession:
    """Targeted synthesis on the prepared objects of one folder with one hand.

    Args:
        hand: registered hand name or hand.yaml path.
        objects_dir: folder of prepared objects.
        device: Warp device of the alignment (``cpu`` or ``cuda``).
        friction: validation friction preset.
        samples: alignment samples of a call's first round (doubled after a round that kept
            no candidate, up to :data:`MAX_SAMPLES`).
        attempts: candidates refined and validated per round.
        jobs: validation processes.
        nearest_first: refine the kept candidates whose template contacts lie nearest the
            click (else the first ones in the aligner's order).
        registries: plugin registries (default: the installed plugins').
    """

    def __init__(
        self,
        hand: str,
        objects_dir: str | Path,
        *,
        device: str = "cpu",
        friction: str = "normal",
        samples: int = 512,
        attempts: int = 3,
        jobs: int = 1,
        nearest_first: bool = True,
        registries: Any = None,
    ) -> None:
        from dexonomy_core.grasp_metrics import GraspMetricsEvaluator
        from dexonomy_core.hand import load_hand
        from dexonomy_core.objects.folder import prepared_object_records
        from dexonomy_core.pipeline import Pipeline
        from dexonomy_core.plugins import or_installed
        from dexonomy_core.stages import RunContext
        from dexonomy_core.taxonomy import default_taxonomy
        from dexonomy_core.templates import TemplateLibrary

        regs = or_installed(registries)
        self.registries = regs
        self.hand = load_hand(hand, hands=regs.hands)
        self.taxonomy = default_taxonomy(regs.taxonomy)
        self.library = TemplateLibrary(self.hand, taxonomy=regs.taxonomy)
        self.objects_dir = Path(objects_dir).resolve()
        self.objects = {o.id: o for o in prepared_object_records(self.objects_dir)}
        self.samples, self.attempts, self.nearest_first = samples, attempts, nearest_first
        get = regs.stages.get_stage
        stages = [
            get("align", regs.stages.default_name("align", device))({"device": device, "dedup_max_per_group": 4 * attempts}),
            get("refine", regs.stages.default_name("refine", device))({}),
            get("validate", regs.stages.default_name("validate", device))({"friction": friction, "jobs": jobs}),
        ]  # fmt: skip
        context = RunContext(
            hand=self.hand,
            templates=self.library,
            objects=tuple(self.objects.values()),
            objects_dir=self.objects_dir,
            seed=0,
            device=device,
            registries=regs,
        )
        self.pipeline = Pipeline(stages, sinks=[], registries=regs, context=context)
        self.pipeline.open()
        self.evaluator = GraspMetricsEvaluator(self.hand)
        self.calls = 0
        self._template_points: dict[str, np.ndarray] = {}

    def _nearest_template_contact_m(self, candidate: Any, point_m: np.ndarray) -> float:
        """Distance (m) from the click to the nearest template contact of an alignment
        candidate, its hand at the template's joints, in the object frame."""
        from dexonomy_core.so3 import quat_to_matrix
        from dexonomy_core.templates import template_geometry

        name = candidate.template
        if name not in self._template_points:
            self._template_points[name] = template_geometry(self.hand, self.library.get(name)).contact_points
        pose = np.asarray(candidate.T_hand_obj)
        in_obj = (self._template_points[name] - pose[:3]) @ quat_to_matrix(pose[3:])  # R^T (p - t)
        return float(np.linalg.norm(in_obj - point_m, axis=1).min())

    def types(self) -> list[str]:
        """The grasp-type slugs this hand has templates for (``fingertip`` included)."""
        return sorted({t.grasp_type for t in self.library})

    def grasp_at(
        self,
        object_id: str,
        point: Any,
        grasp_type: str,
        *,
        scale: float = 0.1,
        radius_m: float = DEFAULT_RADIUS_M,
        budget_s: float = 5.0,
        count: int = 1,
        seed: int = 0,
        on_round: Callable[[GraspAtResult], None] | None = None,
    ) -> GraspAtResult:
        """Validated grasps of ``grasp_type`` on ``object_id`` at ``scale`` with a contact near
        ``point``: alignment rounds (contact points drawn within ``radius_m`` of the click),
        each refined and validated, until ``count`` hold or ``budget_s`` is spent.
        ``on_round`` is called after each round with the result so far (its ``grasps`` not yet
        ranked), for a progress display.

        Raises:
            ConfigError: an unknown object or type, a type without templates for this hand, or
                a point with no object surface within ``radius_m``.
        """
        from dexonomy_core.errors import StageError
        from dexonomy_core.pipeline import adapt
        from dexonomy_core.records import AlignmentRequest, SurfaceFocus
        from dexonomy_core.sim.scene import load_convex_pieces
        from dexonomy_core.synth import attempt_records
        from dexonomy_core.taxonomy import resolve_grasp_types

        start = time.perf_counter()
        obj = self.objects.get(object_id)
        if obj is None:
            raise ConfigError(
                f"no prepared object {object_id!r} in {self.objects_dir}",
                f"pick one of: {', '.join(sorted(self.objects)) or '(none)'}",
            )
        types = resolve_grasp_types(grasp_type, taxonomy=self.taxonomy)
        templates = tuple(self.library.of_types([t.slug for t in types]))
        if not templates:
            raise ConfigError(
                f"hand {self.hand.name} has no template of {grasp_type}",
                f"pick a type it has: {', '.join(self.types())}",
            )
        point = np.asarray(point, dtype=np.float64).reshape(3)
        if not (np.isfinite(point).all() and scale > 0 and radius_m > 0):
            raise ConfigError(
                f"point {point.tolist()}, scale {scale} m, radius {radius_m} m",
                "give a finite point and positive sizes",
            )
        focus = SurfaceFocus(point=point, radius=radius_m / scale)
        point_m = point * scale
        cobj = self.evaluator.object((obj.id, scale), load_convex_pieces(Path(obj.folder), scale))
        self.calls += 1
        out = GraspAtResult()
        held: list[tuple[float, Any]] = []
        samples = self.samples
        while len(held) < count and (out.rounds == 0 or time.perf_counter() - start < budget_s):
            request = AlignmentRequest(
                batch_id=f"at{self.calls}:{out.rounds}",
                hand=self.hand.name,
                templates=templates,
                objects=(obj,),
                scales=(scale,),
                samples=samples,
                seed=seed + out.rounds,
                focus=focus,
            )
            out.rounds += 1
            try:
                align_result = self.pipeline.run_stage("align", request)
            except StageError as exc:  # e.g. no surface at the click: the caller's input
                raise ConfigError(exc.what, exc.fix) from None
            kept = adapt(align_result.output, "refine")
            if self.nearest_first:
                kept = sorted(kept, key=lambda c: self._nearest_template_contact_m(c, point_m))
            candidates = kept[: self.attempts]
            refine_result = self.pipeline.run_stage("refine", candidates)
            validate_result = self.pipeline.run_stage("validate", refine_result.output)
            grasps = attempt_records(
                candidates, align_result, refine_result, validate_result, self.library, self.evaluator, cobj
            )
            out.attempts += grasps
            if not candidates:  # a hard spot: draw more next round
                samples = min(MAX_SAMPLES, 2 * samples)
            held += [(nearest_contact_m(g, point_m), g) for g in grasps if g.success]
            if held and out.seconds_to_first is None:
                out.seconds_to_first = time.perf_counter() - start
            if on_round is not None:
                out.grasps = [g for _, g in held]
                out.seconds = time.perf_counter() - start
                on_round(out)
        held.sort(key=lambda dg: dg[0])
        out.grasps = [g for _, g in held[:count]]
        out.distances_m = [d for d, _ in held[:count]]
        out.seconds = time.perf_counter() - start
        return out

    def close(self) -> None:
        """Release the stages (worker processes, devices)."""
        self.pipeline.close()

    def __enter__(self) -> GraspAtSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def write_result(
    out: str | Path,
    result: GraspAtResult,
    *,
    hand: str,
    object_id: str,
    point: Any,
    grasp_type: str,
    scale: float,
    objects_dir: str | Path | None = None,
) -> Path:
    """Write a call's attempts as a dataset folder of ``synth``'s schema (one unit), the click
    and the ranked grasp ids in its manifest's meta (``objects_dir``: where the object lies,
    for the exports); returns the folder."""
    from dexonomy_core.dataset import DatasetWriter
    from dexonomy_core.dataset.schema import UnitKey

    out = Path(out)
    if out.exists() and any(out.iterdir()):
        raise ConfigError(f"{out} is not empty", "give a new folder for the grasps")
    meta: dict[str, Any] = {
        "hand": hand,
        "type": {"given": grasp_type},
        "grasp_at": {
            "object_id": object_id,
            "point": [float(x) for x in np.asarray(point, dtype=np.float64).reshape(3)],
            "frame": "prepared object, normalised (mesh/simplified.obj)",
            "scale_m": scale,
            "best": [g.id for g in result.grasps],
            "distances_m": result.distances_m,
            "seconds_to_first": result.seconds_to_first,
            "seconds": result.seconds,
            "rounds": result.rounds,
        },
    }
    if objects_dir is not None:
        meta["objects_dir"] = str(Path(objects_dir).resolve())
    with DatasetWriter(out, meta=meta, flush_units=1) as writer:
        writer.add_unit(UnitKey(object_id, scale, 0), result.attempts, stats={})
    return out
