"""Initial object poses, exactly as the paper samples them (numpy, seeded).

For each sample: a random template, a random contact of it, an object (random, or one
stratum per object and scale), an area-uniform random point on the object's query surface, and a
scale from the list. The object is placed so that the surface point coincides with the hand
contact and its outward normal is opposite to the hand normal (``R n_out = −n_h``); then it is
turned about that normal by an angle drawn uniformly on [0, 2π).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from dexonomy_plugins.align_warp.arrays import AlignmentInputs, ObjectArrays

from dexonomy_core.errors import StageError
from dexonomy_core.so3 import quat_between, quat_from_axis_angle, quat_multiply, quat_to_matrix


@dataclass
class InitialSamples:
    """N initial poses.

    Attributes:
        template_index, contact_index, object_index: (N,) int.
        scale: (N,) float64, metres.
        obj_quat: (N, 4) w,x,y,z, T_root_obj rotation.
        obj_pos: (N, 3) metres, T_root_obj translation.
        surface_point: (N, 3) normalised object frame: the sampled surface point.
        in_plane_angle: (N,) radians in [0, 2π).
    """

    template_index: np.ndarray
    object_index: np.ndarray
    contact_index: np.ndarray
    scale: np.ndarray
    obj_quat: np.ndarray
    obj_pos: np.ndarray
    surface_point: np.ndarray
    in_plane_angle: np.ndarray

    def __len__(self) -> int:
        return len(self.template_index)


def face_normals_and_areas(obj: ObjectArrays) -> tuple[np.ndarray, np.ndarray]:
    """(F, 3) unit outward face normals and (F,) areas (normalised units²)."""
    v = obj.vertices[obj.faces]
    cross = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    norm = np.linalg.norm(cross, axis=1)
    return cross / np.maximum(norm, 1e-300)[:, None], 0.5 * norm


def sample_surface(
    obj: ObjectArrays, n: int, rng: np.random.Generator, cache: dict | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Area-uniform random points on the surface and their outward face normals, (n, 3) each."""
    key = id(obj)
    if cache is not None and key in cache:
        normals, cdf = cache[key]
    else:
        normals, areas = face_normals_and_areas(obj)
        cdf = np.cumsum(areas)
        cdf /= cdf[-1]
        if cache is not None:
            cache[key] = (normals, cdf)
    face = np.minimum(np.searchsorted(cdf, rng.random(n), side="right"), len(cdf) - 1)
    r1 = np.sqrt(rng.random(n))
    r2 = rng.random(n)
    v = obj.vertices[obj.faces[face]]
    pts = (1 - r1)[:, None] * v[:, 0] + (r1 * (1 - r2))[:, None] * v[:, 1] + (r1 * r2)[:, None] * v[:, 2]
    return pts, normals[face]


def sample_surface_near(
    obj: ObjectArrays, n: int, rng: np.random.Generator, centre: np.ndarray, radius: float
) -> tuple[np.ndarray, np.ndarray]:
    """Area-uniform random points of the surface within ``radius`` of ``centre`` and their
    outward face normals, (n, 3) each; a StageError when no surface lies there."""
    v = obj.vertices[obj.faces]
    reach = np.linalg.norm(v - centre, axis=2).min(axis=1) <= radius + np.linalg.norm(
        v - v.mean(axis=1, keepdims=True), axis=2
    ).max(axis=1)
    if not reach.any():
        raise StageError(
            f"no surface of {obj.name} within {radius:g} of {np.round(centre, 4).tolist()} (normalised frame)",
            "pick a point on the object's surface (mesh/simplified.obj) or a larger radius",
        )
    near = ObjectArrays(name=obj.name, vertices=obj.vertices, faces=obj.faces[reach])
    pts, normals = np.empty((0, 3)), np.empty((0, 3))
    for _ in range(64):  # rejection: keep the points of the faces in reach that lie in the region
        p, nrm = sample_surface(near, max(4 * n, 64), rng)
        inside = np.linalg.norm(p - centre, axis=1) <= radius
        pts, normals = np.vstack([pts, p[inside]]), np.vstack([normals, nrm[inside]])
        if len(pts) >= n:
            return pts[:n], normals[:n]
    raise StageError(
        f"too little surface of {obj.name} within {radius:g} of {np.round(centre, 4).tolist()}",
        "pick a point on the object's surface or a larger radius",
    )


def sample_initial_poses(inputs: AlignmentInputs) -> InitialSamples:
    """Draw ``inputs.total_samples`` initial poses with ``inputs.seed``."""
    rng = np.random.default_rng(inputs.seed)
    n = inputs.total_samples
    n_obj, scales = len(inputs.objects), np.asarray(inputs.scales, dtype=np.float64)
    if inputs.stratified:
        obj_idx = np.repeat(np.arange(n_obj), len(scales) * inputs.samples)
        scale = np.tile(np.repeat(scales, inputs.samples), n_obj)
    else:
        obj_idx = rng.integers(0, n_obj, n)
        scale = scales[rng.integers(0, len(scales), n)]
    tpl_idx = rng.integers(0, len(inputs.templates), n)
    m = np.array([t.n_contacts for t in inputs.templates])
    contact_idx = np.floor(rng.random(n) * m[tpl_idx]).astype(np.int64)
    contact_idx = np.minimum(contact_idx, m[tpl_idx] - 1)
    angle = rng.random(n) * (2.0 * np.pi)

    p_hand = np.empty((n, 3))
    n_hand = np.empty((n, 3))
    for t, tpl in enumerate(inputs.templates):
        sel = tpl_idx == t
        p_hand[sel] = tpl.points[contact_idx[sel]]
        n_hand[sel] = tpl.normals[contact_idx[sel]]
    x_obj = np.empty((n, 3))
    n_out = np.empty((n, 3))
    cache: dict = {}
    for o, obj in enumerate(inputs.objects):
        sel = np.flatnonzero(obj_idx == o)
        if inputs.focus is None:
            x_obj[sel], n_out[sel] = sample_surface(obj, len(sel), rng, cache)
        else:
            x_obj[sel], n_out[sel] = sample_surface_near(obj, len(sel), rng, *inputs.focus)

    q_align = quat_between(n_out, -n_hand)  # R n_out = −n_h
    q = quat_multiply(quat_from_axis_angle(n_hand, angle), q_align)
    rot = quat_to_matrix(q)
    pos = p_hand - scale[:, None] * np.einsum("nij,nj->ni", rot, x_obj)
    return InitialSamples(
        template_index=tpl_idx,
        object_index=obj_idx,
        contact_index=contact_idx,
        scale=scale,
        obj_quat=q,
        obj_pos=pos,
        surface_point=x_obj,
        in_plane_angle=angle,
    )
