"""The alignment's post-filters, in the order they run (paper §IV-B, METHOD.md §2).

Each filter is a small object that carries its name, says (from the config) what fails it, and
selects the samples that pass: :data:`ALIGN_FILTERS` is the order, and the names and reasons in
every report and log come from these objects.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from dexonomy_plugins.align_warp.config import AlignConfig
from dexonomy_plugins.align_warp.dedup import farthest_point_select

from dexonomy_core.errors import StageError

if TYPE_CHECKING:
    from dexonomy_plugins.align_warp.arrays import AlignmentInputs
    from dexonomy_plugins.align_warp.sampling import InitialSamples
    from dexonomy_plugins.align_warp.stage import PoseEvaluation, WarpScene


@dataclass
class FilterInput:
    """What the filters look at: the optimised poses and how each fits its template.

    Attributes:
        cfg: the stage's config.
        inputs: templates, objects, scales of the request.
        samples: the initial samples (template and object of each).
        scene: the Warp scene (meshes, skeletons) on the stage's device.
        params: (N, 8) optimised pose parameters.
        ev: contact errors of the optimised poses.
        quality_fn: batched grasp-quality QP, or None (the quality filter is then skipped).
        quality: (N,) residual per sample, filled by the quality filter (NaN where not computed).
        skipped: names of filters that did not run (switched off or without a QP).
    """

    cfg: AlignConfig
    inputs: AlignmentInputs
    samples: InitialSamples
    scene: WarpScene
    params: np.ndarray
    ev: PoseEvaluation
    quality_fn: Any = None
    quality: np.ndarray = field(default_factory=lambda: np.zeros(0))
    skipped: list[str] = field(default_factory=list)


class AlignFilter:
    """One post-filter: ``select`` returns the samples of ``alive`` that pass (indices into the
    samples, in the order they go on), ``reason`` what failed, said from the config."""

    name: ClassVar[str]

    def reason(self, cfg: AlignConfig) -> str:
        raise NotImplementedError

    def select(self, x: FilterInput, alive: np.ndarray) -> np.ndarray:
        raise NotImplementedError


class PoseSanity(AlignFilter):
    """The object centre lies on the palm side of the hand."""

    name = "pose_sanity"

    def reason(self, cfg: AlignConfig) -> str:
        return (
            f"object centre not on the palm side (cos ≤ {cfg.palm_side_min_cos} and "
            f"≥ {cfg.palm_side_near * 100:g} cm from the palm)"
        )

    def select(self, x: FilterInput, alive: np.ndarray) -> np.ndarray:
        tpl = x.samples.template_index[alive]
        palm_n = np.array([t.palm_normal for t in x.inputs.templates])[tpl]
        palm_o = np.array([t.palm_origin for t in x.inputs.templates])[tpl]
        rel = x.ev.pos[alive] - palm_o
        r = np.linalg.norm(rel, axis=1)
        cos_palm = np.sum(rel * palm_n, axis=1) / np.maximum(r, 1e-12)
        return alive[(r < x.cfg.palm_side_near) | (cos_palm > x.cfg.palm_side_min_cos)]


def contact_match(
    dist: np.ndarray,
    cos: np.ndarray,
    valid: np.ndarray,
    cfg: AlignConfig,
    depth: np.ndarray | None = None,
) -> np.ndarray:
    """(N,) bool: the contact-match rule of :class:`AlignConfig` over (N, M) contact errors.

    ``dist`` in metres, ``cos`` of the normal mismatch, ``valid`` marks each sample's real
    contacts (templates of fewer contacts are padded), ``depth`` (metres, optional) how far each
    contact lies inside the object: one deeper than ``cfg.max_contact_depth`` is not tight."""
    tight = (dist <= cfg.max_contact_dist) & (cos >= np.cos(np.radians(cfg.max_contact_angle_deg)))
    if depth is not None and cfg.max_contact_depth is not None:
        tight &= depth <= cfg.max_contact_depth
    loose = (dist <= cfg.max_contact_dist_loose) & (
        cos >= np.cos(np.radians(cfg.max_contact_angle_loose_deg))
    )
    m = valid.sum(axis=1)
    need = np.ceil(cfg.contact_match_fraction * m - 1e-9)
    return np.all(loose | ~valid, axis=1) & ((tight & valid).sum(axis=1) >= need)


class ContactMatch(AlignFilter):
    """Each template contact near the object surface, its normal aligned (real units)."""

    name = "contact_match"

    def reason(self, cfg: AlignConfig) -> str:
        energy = f", or L > {cfg.max_energy}" if cfg.max_energy is not None else ""
        depth = (
            f" and at most {cfg.max_contact_depth * 1000:g} mm inside the object"
            if cfg.max_contact_depth is not None
            else ""
        )
        return (
            f"fewer than {cfg.contact_match_fraction:.0%} of the contacts within {cfg.max_contact_dist * 1000:g} mm "
            f"and {cfg.max_contact_angle_deg:g}°{depth}, or a contact beyond {cfg.max_contact_dist_loose * 1000:g} mm "
            f"or {cfg.max_contact_angle_loose_deg:g}°{energy}"
        )

    def select(self, x: FilterInput, alive: np.ndarray) -> np.ndarray:
        ev = x.ev
        ok = contact_match(ev.dist[alive], ev.cos[alive], ev.valid[alive], x.cfg, ev.depth[alive])
        if x.cfg.max_energy is not None:
            ok &= ev.energy[alive] <= x.cfg.max_energy
        return alive[ok]


def skeleton_hits(scene: WarpScene, params: np.ndarray, sample: np.ndarray, cfg: AlignConfig) -> np.ndarray:
    """(K,) int: skeleton segments of each listed sample that cross or lie inside the object."""
    from dexonomy_core.warp_support import import_warp

    wp = import_warp()
    from dexonomy_plugins.align_warp import kernels

    k = len(sample)
    hit = wp.zeros(max(k, 1), dtype=int, device=scene.device)
    if k:
        p: Any = wp.array(params.astype(np.float32), dtype=float, device=scene.device)
        wp.launch(
            kernels.skeleton_kernel,
            dim=(k, scene.s_max),
            inputs=[
                p,
                wp.array(sample.astype(np.int32), dtype=int, device=scene.device),
                scene.tpl_idx,
                scene.obj_idx,
                scene.mesh_ids,
                scene.seg_a,
                scene.seg_b,
                scene.n_segments,
                int(cfg.skeleton_inside_test),
                float(cfg.winding_accuracy),
            ],
            outputs=[hit],
            device=scene.device,
        )
    wp.synchronize_device(scene.device)
    return hit.numpy()[:k]


class Skeleton(AlignFilter):
    """No segment of the hand's skeleton crosses (or lies inside) the object."""

    name = "skeleton"

    def reason(self, cfg: AlignConfig) -> str:
        return "a skeleton segment crosses the object" + (
            " or lies inside it" if cfg.skeleton_inside_test else ""
        )

    def select(self, x: FilterInput, alive: np.ndarray) -> np.ndarray:
        if not x.cfg.skeleton_filter:
            x.skipped.append(self.name)
            return alive
        return alive[skeleton_hits(x.scene, x.params, alive, x.cfg) == 0]


class Quality(AlignFilter):
    """The contacts can resist any wrench: grasp-quality QP residual below a threshold."""

    name = "quality"

    def reason(self, cfg: AlignConfig) -> str:
        return f"grasp-quality residual e ≥ {cfg.quality_threshold:g} (μ = {cfg.quality_mu[0]:g}/{cfg.quality_mu[1]:g})"

    def select(self, x: FilterInput, alive: np.ndarray) -> np.ndarray:
        if x.quality_fn is None:
            x.skipped.append(self.name)
            return alive
        if len(alive) == 0:
            return alive
        ev = x.ev
        e = np.asarray(
            x.quality_fn(
                ev.points_obj[alive],
                ev.normals_obj[alive],
                x.scene.n_contacts_np[x.samples.template_index[alive]],
                x.cfg.quality_mu,
                ev.scale[alive],
            ),
            dtype=np.float64,
        ).reshape(-1)
        if len(e) != len(alive):
            raise StageError(
                f"quality_fn returned {len(e)} values for {len(alive)} grasps",
                "return one residual per grasp",
            )
        x.quality[alive] = e
        return alive[np.isfinite(e) & (e < x.cfg.quality_threshold)]


class Dedup(AlignFilter):
    """Farthest-point de-duplication per object (or object and template), lowest energy first."""

    name = "dedup"

    def reason(self, cfg: AlignConfig) -> str:
        return f"within {cfg.dedup_min_distance:g} of a kept pose, or over {cfg.dedup_max_per_group} per {cfg.dedup_group}"

    def select(self, x: FilterInput, alive: np.ndarray) -> np.ndarray:
        cfg, samples, ev = x.cfg, x.samples, x.ev
        if len(alive) == 0:
            return alive
        group = samples.object_index[alive].astype(np.int64)
        if cfg.dedup_group == "object_template":
            group = group * (int(samples.template_index.max()) + 1) + samples.template_index[alive]
        out = []
        for g in np.unique(group):
            members = alive[group == g]
            order = np.argsort(ev.energy[members], kind="stable")
            picked = farthest_point_select(
                ev.quat[members],
                ev.pos[members],
                ev.scale[members],
                order,
                max_count=cfg.dedup_max_per_group,
                min_distance=cfg.dedup_min_distance,
                w_rot=cfg.dedup_w_rot,
                w_trans=cfg.dedup_w_trans,
                w_scale=cfg.dedup_w_scale,
            )
            out.append(members[picked])
        return np.concatenate(out)


ALIGN_FILTERS: tuple[AlignFilter, ...] = (PoseSanity(), ContactMatch(), Skeleton(), Quality(), Dedup())
"""The post-filters in the order they run."""

FILTERS = tuple(f.name for f in ALIGN_FILTERS)
"""Their names, in order (``AlignmentResult.removed_by`` keeps this order)."""


def filter_reasons(cfg: AlignConfig) -> dict[str, str]:
    """Each filter's criterion, said as what failed (for reports and logs)."""
    return {f.name: f.reason(cfg) for f in ALIGN_FILTERS}
