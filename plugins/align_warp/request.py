"""Wiring of the Warp aligner to the framework's records: templates -> TemplateArrays (forward
kinematics on the CPU, once per template), prepared objects -> ObjectArrays (their query
surface), and the plain-array result -> an :class:`~dexonomy_core.records.AlignmentBatch`.

This keeps the GPU hot path on warp + numpy alone: everything hand-specific happens here.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from dexonomy_plugins.align_warp.arrays import AlignmentInputs, AlignmentResult, ObjectArrays, TemplateArrays

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import AlignmentBatch, AlignmentRequest, GraspTemplate, PreparedObject


def template_arrays(
    hand: LoadedHand, template: GraspTemplate, palm_contact_weight: float = 1.0
) -> TemplateArrays:
    """A template's contacts and the hand's skeleton in the root frame at the template pose;
    contacts on the hand's palm links weigh ``palm_contact_weight`` in the energy, others 1."""
    from dexonomy_core.templates import template_geometry

    geo = template_geometry(hand, template)
    palm = set(hand.description.palm_links)
    groups = [[i for i, g in enumerate(geo.contact_group) if g == k] for k in range(len(geo.group_names))]
    palm_origin = np.asarray(hand.description.grasp_centre, float) - 0.03 * geo.palm_normal
    return TemplateArrays(
        name=template.name,
        points=geo.contact_points,
        normals=geo.contact_normals,
        segments=geo.skeleton,
        palm_normal=geo.palm_normal,
        palm_origin=palm_origin,
        required_groups=groups,
        contact_links=list(geo.contact_links),
        weights=np.array([palm_contact_weight if ln in palm else 1.0 for ln in geo.contact_links]),
    )


def object_arrays(obj: PreparedObject) -> ObjectArrays:
    """A prepared object's query surface (normalised frame)."""
    from pathlib import Path

    from dexonomy_core.objects.mesh_io import read_obj

    vertices, faces = read_obj(Path(obj.folder) / obj.query_mesh)
    return ObjectArrays(name=obj.id, vertices=vertices, faces=faces)


def inputs_from_request(
    request: AlignmentRequest, hand: LoadedHand, seed: int, palm_contact_weight: float = 1.0
) -> AlignmentInputs:
    return AlignmentInputs(
        templates=[template_arrays(hand, t, palm_contact_weight) for t in request.templates],
        objects=[object_arrays(o) for o in request.objects],
        scales=list(request.scales),
        samples=request.samples,
        seed=seed,
        focus=None if request.focus is None else (request.focus.point, request.focus.radius),
    )


def batch_from_result(request: AlignmentRequest, result: AlignmentResult) -> AlignmentBatch:
    """Every initial sample as one row of an AlignmentBatch; kept rows carry their pose."""
    from dexonomy_plugins.align_warp.config import AlignConfig
    from dexonomy_plugins.align_warp.filters import FILTERS, filter_reasons

    from dexonomy_core.records import AlignmentBatch

    n = result.samples
    pose = np.full((n, 7), np.nan)
    energy = np.full(n, np.nan)
    scale = np.full(n, np.nan)
    extra = {k: np.full(n, np.nan) for k in ("max_contact_distance_m", "max_contact_angle_deg", "quality")}
    c = result.candidates
    idx = np.asarray(c.sample_index, int)
    pose[idx, :3] = c.obj_pos
    pose[idx, 3:] = c.obj_quat
    energy[idx] = c.energy
    # the kernels work in float32: snap a scale that was not optimised back to the requested one
    requested = np.asarray(request.scales, float)
    cand_scale = np.asarray(c.scale, float)
    nearest = (
        requested[np.abs(cand_scale[:, None] - requested[None, :]).argmin(axis=1)]
        if len(cand_scale)
        else cand_scale
    )
    scale[idx] = np.where(
        np.abs(nearest - cand_scale) <= 1e-6 * np.maximum(nearest, 1e-9), nearest, cand_scale
    )
    extra["max_contact_distance_m"][idx] = c.max_contact_dist
    extra["max_contact_angle_deg"][idx] = c.max_contact_angle_deg
    extra["quality"][idx] = c.quality
    reasons = filter_reasons(AlignConfig.from_mapping(result.config))
    # Rejected rows: their scale is the one drawn for them (the request's scales, stratified).
    if np.isnan(scale).any() and len(request.scales) == 1:
        scale[np.isnan(scale)] = request.scales[0]
    scale = np.where(np.isnan(scale), 0.0, scale)
    return AlignmentBatch(
        batch_id=request_batch_id(request),
        hand=request.hand,
        object_ids=tuple(result.object_names),
        template_names=tuple(result.template_names),
        template_types=tuple(
            next(t.grasp_type for t in request.templates if t.name == name) for name in result.template_names
        ),
        filter_names=FILTERS,
        filter_reasons=tuple(reasons[f] for f in FILTERS),
        sample_id=np.arange(n, dtype=np.int64),
        object_index=np.asarray(result.sample_object_index, np.int32),
        template_index=np.asarray(result.sample_template_index, np.int32),
        scale=scale,
        T_hand_obj=pose,
        energy=energy,
        rejected_by=np.asarray(result.removed_at, np.int16),
        values=extra,
    )


def request_batch_id(request: AlignmentRequest) -> str:
    return request.batch_id
