"""Signed distances between a hand and an object made of convex pieces, with coal.

Everything here is convex-vs-convex (GJK + EPA): coal gives true penetration depths only between
convex shapes, so hand mesh geoms become the convex hulls of their vertices (what MuJoCo collides
with too) and an object is a list of convex pieces (e.g. a CoACD decomposition).

Conventions
-----------
* Signed distance: metres, positive = separated, negative = penetration depth (the minimum
  translation that separates the two shapes).
* A link or segment against a multi-piece object gets the **minimum over pairs** (its geoms ×
  the object's pieces). Where pieces overlap, a penetration is the deepest single-piece one, a
  lower bound on the depth into the union.
* Link poses come in ``(..., L, 4, 4)`` float64 (``T_world_link``, any common frame) in the order
  of ``HandCollision.link_names`` -- pass ``HandKinematics.link_poses`` output straight in when
  both were built from the same hand. Leading batch dimensions are kept in the results.
* Witness points (where cheap: coal returns them with each query) are in the same frame as the
  poses: ``point_hand`` on the hand geometry, ``point_object`` on the object; NaN where a pair was
  skipped by the ``cutoff``.
* ``cutoff`` (metres, optional): pairs whose bounding spheres are farther apart than it are not
  queried; a link/segment with every pair skipped reports ``+inf``. Use it when only contacts and
  penetrations matter (refinement, validation), leave it ``None`` for exact distances everywhere.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.errors import HandDescriptionError, ObjectError, UnknownNameError
from dexonomy_core.hand.geometry import link_geometries

if TYPE_CHECKING:  # pragma: no cover
    import mujoco

__all__ = [
    "ConvexObject",
    "DistanceResult",
    "HandCollision",
    "SelfCollisionResult",
    "signed_distance_segments_object",
]

_GJK_TOLERANCE = 1e-9


def _request() -> Any:
    import coal

    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    req.gjk_tolerance = _GJK_TOLERANCE
    return req


def _transform(T: np.ndarray) -> Any:
    import coal

    return coal.Transform3s(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))


def _convex_hull(vertices: np.ndarray) -> Any:
    """coal convex hull of (V, 3) float64 vertices (metres)."""
    import coal

    points = coal.StdVec_Vec3s()
    for p in np.asarray(vertices, dtype=np.float64):
        points.append(p)
    return coal.Convex.convexHull(points, False, None)


# ---------------------------------------------------------------------------------------------
# Geometry records
# ---------------------------------------------------------------------------------------------


@dataclass
class ConvexObject:
    """An object as convex pieces in its own frame.

    Build with :meth:`from_pieces`. ``pieces`` are coal convex hulls of the scaled vertices;
    ``centres`` (P, 3) and ``radii`` (P,) their bounding spheres (metres, object frame).
    """

    pieces: list[Any]
    centres: np.ndarray
    radii: np.ndarray
    scale: float = 1.0
    vertices: list[np.ndarray] = field(default_factory=list)

    @classmethod
    def from_pieces(cls, pieces: Iterable[Any], scale: float = 1.0) -> ConvexObject:
        """Convex pieces from vertex arrays or meshes.

        Args:
            pieces: each a (V, 3) array of vertices (object frame, metres before ``scale``) or
                an object with a ``vertices`` attribute (a ``trimesh.Trimesh``); each piece
                becomes the convex hull of its vertices.
            scale: uniform scale applied to every vertex about the object-frame origin.

        Raises:
            ObjectError: no pieces, a piece with fewer than 4 vertices, or a non-positive scale.
        """
        if not scale > 0:
            raise ObjectError(f"object scale {scale!r} is not positive", "give a scale > 0")
        hulls, centres, radii, verts = [], [], [], []
        for i, piece in enumerate(pieces):
            v = np.asarray(getattr(piece, "vertices", piece), dtype=np.float64)
            if v.ndim != 2 or v.shape[1] != 3 or v.shape[0] < 4 or not np.all(np.isfinite(v)):
                raise ObjectError(
                    f"object piece {i} has vertices of shape {v.shape} (or non-finite values)",
                    "give each piece as a (V>=4, 3) finite vertex array or a trimesh mesh",
                )
            v = v * float(scale)
            centre = 0.5 * (v.min(axis=0) + v.max(axis=0))
            hulls.append(_convex_hull(v))
            centres.append(centre)
            radii.append(float(np.linalg.norm(v - centre, axis=1).max()))
            verts.append(v)
        if not hulls:
            raise ObjectError("the object has no convex pieces", "give at least one piece (e.g. run CoACD)")
        return cls(hulls, np.array(centres), np.array(radii), float(scale), verts)

    def __len__(self) -> int:
        return len(self.pieces)


@dataclass
class DistanceResult:
    """Signed distances with witness points.

    Attributes:
        distance: (..., M) float64 signed distance, metres (negative = penetration; +inf where
            every pair was beyond the cutoff).
        point_hand: (..., M, 3) witness point on the hand link / segment capsule, pose frame.
        point_object: (..., M, 3) witness point on the object, pose frame.
        names: the M names (links or segment indices) the last axis refers to.
    """

    distance: np.ndarray
    point_hand: np.ndarray
    point_object: np.ndarray
    names: list[str]


@dataclass
class SelfCollisionResult:
    """Signed distances between pairs of non-adjacent links.

    Attributes:
        pairs: the P link pairs checked (parent-child and excluded pairs left out).
        distance: (..., P) float64 signed distance, metres; +inf where beyond the cutoff.
        point_a, point_b: (..., P, 3) witness points on the first / second link, pose frame.
    """

    pairs: list[tuple[str, str]]
    distance: np.ndarray
    point_a: np.ndarray
    point_b: np.ndarray

    @property
    def depth(self) -> np.ndarray:
        """(..., P) penetration depth, metres, >= 0 (0 where not touching)."""
        return np.clip(-self.distance, 0.0, None)

    @property
    def max_depth(self) -> np.ndarray:
        """(...) deepest penetration over all pairs, metres (0 with no pair)."""
        if self.distance.shape[-1] == 0:
            return np.zeros(self.distance.shape[:-1])
        return self.depth.max(axis=-1)

    def penetrating(self, tolerance: float = 0.0) -> list[tuple[str, str, float]]:
        """Pairs penetrating deeper than ``tolerance`` (metres) in a single configuration."""
        if self.distance.ndim != 1:
            raise ValueError("penetrating() needs the result of one configuration (distance of shape (P,))")
        return [(a, b, float(d)) for (a, b), d in zip(self.pairs, self.depth, strict=True) if d > tolerance]


# ---------------------------------------------------------------------------------------------
# Queries
# ---------------------------------------------------------------------------------------------


def _as_batch_poses(T: np.ndarray, trailing: int) -> tuple[np.ndarray, tuple[int, ...]]:
    """Flatten (..., [M,] 4, 4) to (B, [M,] 4, 4); return the leading shape."""
    T = np.asarray(T, dtype=np.float64)
    if T.ndim < 2 + trailing or T.shape[-2:] != (4, 4):
        raise ValueError(f"poses have shape {T.shape}; give homogeneous transforms (..., 4, 4)")
    lead = T.shape[: T.ndim - 2 - trailing]
    return T.reshape(-1, *T.shape[T.ndim - 2 - trailing :]), lead


def _object_poses(T_world_obj: np.ndarray | None, batch: int) -> np.ndarray:
    if T_world_obj is None:
        return np.broadcast_to(np.eye(4), (batch, 4, 4))
    T = np.asarray(T_world_obj, dtype=np.float64)
    if T.shape == (4, 4):
        return np.broadcast_to(T, (batch, 4, 4))
    T = T.reshape(-1, 4, 4)
    if T.shape[0] != batch:
        raise ValueError(
            f"{T.shape[0]} object poses for {batch} configurations; give one (4, 4) or one per configuration"
        )
    return T


def _candidates(lower: np.ndarray, cutoff: float | None) -> np.ndarray:
    """Indices (M, 2) of the pairs whose bounding-sphere lower bound (A, B) is within the cutoff."""
    if cutoff is None:
        return np.argwhere(np.ones(lower.shape, dtype=bool))
    return np.argwhere(lower <= cutoff)


def _query_pairs(
    geoms_a: Sequence[Any],
    T_a: np.ndarray,
    geoms_b: Sequence[Any],
    T_b: np.ndarray,
    pairs: np.ndarray,
    out_index: np.ndarray,
    n_out: int,
    req: Any,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Minimum signed distance per output slot over the given shape pairs.

    Args:
        geoms_a, geoms_b: coal shapes; T_a (A, 4, 4) and T_b (B, 4, 4) their world poses.
        pairs: (M, 2) indices (into a, into b) to query.
        out_index: (M,) the output slot each pair contributes to (minimum taken).
        n_out: number of output slots.

    Returns:
        distance (n_out,) (+inf for slots without a pair), witness points on a and b
        (n_out, 3) each (NaN there).
    """
    import coal

    dist = np.full(n_out, np.inf)
    pa = np.full((n_out, 3), np.nan)
    pb = np.full((n_out, 3), np.nan)
    tf_a: dict[int, Any] = {}
    tf_b: dict[int, Any] = {}
    for (i, j), o in zip(pairs.tolist(), np.asarray(out_index).tolist(), strict=True):
        if i not in tf_a:
            tf_a[i] = _transform(T_a[i])
        if j not in tf_b:
            tf_b[j] = _transform(T_b[j])
        res = coal.DistanceResult()
        d = coal.distance(geoms_a[i], tf_a[i], geoms_b[j], tf_b[j], req, res)
        if d < dist[o]:
            dist[o] = d
            pa[o] = res.getNearestPoint1()
            pb[o] = res.getNearestPoint2()
    return dist, pa, pb


def _object_lower_bounds(
    centres: np.ndarray, radii: np.ndarray, obj: ConvexObject, T_world_obj: np.ndarray
) -> np.ndarray:
    """(A, P) lower bounds on the distance of shapes (bounding spheres) to each object piece."""
    piece_centres = obj.centres @ T_world_obj[:3, :3].T + T_world_obj[:3, 3]
    gap = np.linalg.norm(centres[:, None] - piece_centres[None], axis=-1)
    return gap - radii[:, None] - obj.radii[None]


def _segment_capsule(a: np.ndarray, b: np.ndarray, radius: float) -> tuple[Any, np.ndarray, float]:
    """coal capsule (z axis along a -> b) of a segment (world points, metres) and its pose."""
    import coal

    axis = b - a
    length = float(np.linalg.norm(axis))
    T = np.eye(4)
    T[:3, 3] = 0.5 * (a + b)
    if length > 1e-12:
        z = axis / length
        helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    return coal.Capsule(float(radius), length), T, 0.5 * length + float(radius)


def signed_distance_segments_object(
    segments: np.ndarray,
    radius: float | np.ndarray,
    obj: ConvexObject,
    T_world_obj: np.ndarray | None = None,
    *,
    cutoff: float | None = None,
) -> DistanceResult:
    """Signed distance of capsules around line segments (a hand's collision skeleton) to an object.

    Args:
        segments: (..., S, 2, 3) float64 segment end points, metres, world frame (map link-frame
            skeletons with ``HandKinematics.points``).
        radius: capsule radius, metres, scalar or (S,); 0 gives the distance of the bare segment.
        obj: the object's convex pieces.
        T_world_obj: (4, 4) or (..., 4, 4) object pose; identity when None.
        cutoff: skip pairs whose bounding spheres are farther apart than this (metres).

    Returns:
        DistanceResult with distance (..., S); ``point_hand`` lies on the capsule surface (on the
        segment for radius 0); ``names`` are the segment indices as strings.
    """
    seg = np.asarray(segments, dtype=np.float64)
    if seg.ndim < 3 or seg.shape[-2:] != (2, 3):
        raise ValueError(f"segments have shape {seg.shape}; give (..., S, 2, 3) end points")
    lead, n_seg = seg.shape[:-3], seg.shape[-3]
    seg = seg.reshape(-1, n_seg, 2, 3)
    radii = np.broadcast_to(np.asarray(radius, dtype=np.float64), (n_seg,))
    if np.any(radii < 0):
        raise ValueError("a capsule radius is negative; give radii >= 0 (metres)")
    T_obj = _object_poses(T_world_obj, seg.shape[0])
    req = _request()
    dist = np.empty((seg.shape[0], n_seg))
    ph = np.empty((seg.shape[0], n_seg, 3))
    po = np.empty((seg.shape[0], n_seg, 3))
    out_index = np.arange(n_seg)
    for bi in range(seg.shape[0]):
        caps = [_segment_capsule(seg[bi, s, 0], seg[bi, s, 1], radii[s]) for s in range(n_seg)]
        T_caps = np.array([c[1] for c in caps]).reshape(n_seg, 4, 4)
        lower = _object_lower_bounds(T_caps[:, :3, 3], np.array([c[2] for c in caps]), obj, T_obj[bi])
        pairs = _candidates(lower, cutoff)
        T_pieces = np.broadcast_to(T_obj[bi], (len(obj), 4, 4))
        dist[bi], ph[bi], po[bi] = _query_pairs(
            [c[0] for c in caps], T_caps, obj.pieces, T_pieces, pairs, out_index[pairs[:, 0]], n_seg, req
        )
    names = [str(s) for s in range(n_seg)]
    return DistanceResult(
        dist.reshape(*lead, n_seg), ph.reshape(*lead, n_seg, 3), po.reshape(*lead, n_seg, 3), names
    )


# ---------------------------------------------------------------------------------------------
# HandCollision
# ---------------------------------------------------------------------------------------------


class HandCollision:
    """coal collision geometry of a hand's links, for object and self-collision queries.

    Args:
        model: compiled MuJoCo model of the hand (e.g. ``LoadedHand.model``).
        link_names: the links in the order poses will be given (default: every body of the
            root's subtree in MuJoCo order, which is ``HandKinematics.link_names``).
        root_body: the hand's root body (default: the body with the free joint, else the
            world's only child).
        exclude_pairs: link pairs never checked for self-collision (order does not matter), on
            top of parent-child pairs and the MJCF's ``<contact><exclude>`` pairs.

    Attributes:
        link_names: (L,) link order of every pose argument.
        geoms: link name -> its collision geometry (:class:`~dexonomy_core.hand.geometry.LinkGeometry`,
            link frame).
        self_pairs: link pairs checked by :meth:`self_collision`: every pair of links with
            collision geoms except bodies welded together (no joint between them), a link and
            its parent link (as MuJoCo filters them), the MJCF's exclusions and ``exclude_pairs``.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        link_names: Sequence[str] | None = None,
        *,
        root_body: str | None = None,
        exclude_pairs: Iterable[Sequence[str]] = (),
    ) -> None:
        import mujoco

        from dexonomy_core.hand.kinematics import _default_root_body

        self.model = model
        root = root_body or _default_root_body(model)
        root_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, root)
        if root_id < 0:
            raise UnknownNameError("body", root, [model.body(b).name for b in range(1, model.nbody)])
        if link_names is None:
            link_names = [model.body(b).name for b in range(model.nbody) if _in_subtree(model, b, root_id)]
        self.link_names = [str(n) for n in link_names]
        self.geoms = link_geometries(model, self.link_names)
        _ensure_collision_geoms(self)
        self._index = {n: i for i, n in enumerate(self.link_names)}
        body_ids = {n: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, n) for n in self.link_names}
        excluded = set()
        for pair in exclude_pairs:
            a, b = (str(x) for x in pair)
            for name in (a, b):
                if name not in self._index:
                    raise UnknownNameError("link", name, self.link_names)
            excluded.add(frozenset((a, b)))
        # The MJCF's own <contact><exclude body1 body2/> pairs are skipped as MuJoCo skips them.
        for signature in np.asarray(model.exclude_signature, dtype=np.int64):
            b1, b2 = int(signature >> 16), int(signature & 0xFFFF)
            excluded.add(frozenset((str(model.body(b1).name), str(model.body(b2).name))))
        with_geoms = [n for n in self.link_names if self.geoms[n]]
        self.self_pairs: list[tuple[str, str]] = []
        weld = {n: int(model.body_weldid[body_ids[n]]) for n in with_geoms}
        parent_weld = {n: int(model.body_weldid[int(model.body_parentid[weld[n]])]) for n in with_geoms}
        for i, a in enumerate(with_geoms):
            for b in with_geoms[i + 1 :]:
                # MuJoCo's rule: bodies welded together (no joint between them) are one link, and
                # a link never collides with its parent link.
                if weld[a] == weld[b] or weld[a] == parent_weld[b] or weld[b] == parent_weld[a]:
                    continue
                if frozenset((a, b)) in excluded:
                    continue
                self.self_pairs.append((a, b))
        # Flat geom arrays for vectorised bounding-sphere culling.
        flat = [(self._index[n], g) for n in self.link_names for g in self.geoms[n]]
        self._geom_link = np.array([li for li, _ in flat], dtype=int)
        self._geom_shape = [g.geometry for _, g in flat]
        self._geom_T = np.array([g.T_link_geom for _, g in flat]).reshape(-1, 4, 4)
        self._geom_radius = np.array([g.radius for _, g in flat], dtype=np.float64)
        first: dict[int, list[int]] = {}
        for gi, (li, _) in enumerate(flat):
            first.setdefault(li, []).append(gi)
        self._link_geoms = first
        ga, gb, owner = [], [], []
        for k, (a, b) in enumerate(self.self_pairs):
            for i in first[self._index[a]]:
                for j in first[self._index[b]]:
                    ga.append(i)
                    gb.append(j)
                    owner.append(k)
        self._pair_ga = np.array(ga, dtype=int)
        self._pair_gb = np.array(gb, dtype=int)
        self._pair_owner = np.array(owner, dtype=int)

    @classmethod
    def from_loaded_hand(cls, hand: Any, link_names: Sequence[str] | None = None) -> HandCollision:
        """Collision geometry of a ``LoadedHand``, with the exclusions of its description."""
        collision = getattr(hand.description, "collision", None)
        pairs = getattr(collision, "exclude_pairs", None) or []
        return cls(hand.model, link_names, root_body=hand.root_body, exclude_pairs=pairs)

    def _check_links(self, link_poses: np.ndarray) -> tuple[np.ndarray, tuple[int, ...]]:
        T, lead = _as_batch_poses(link_poses, trailing=1)
        if T.shape[1] != len(self.link_names):
            raise ValueError(
                f"{T.shape[1]} link poses for {len(self.link_names)} links; give (..., L, 4, 4) in link_names order"
            )
        return T, lead

    def signed_distance_links_object(
        self,
        link_poses: np.ndarray,
        obj: ConvexObject,
        T_world_obj: np.ndarray | None = None,
        *,
        links: Sequence[str] | None = None,
        cutoff: float | None = None,
    ) -> DistanceResult:
        """Per link, the signed distance of its collision geoms to the object.

        Args:
            link_poses: (..., L, 4, 4) ``T_world_link`` in ``link_names`` order.
            obj: the object's convex pieces.
            T_world_obj: (4, 4) or (..., 4, 4) object pose; identity when None.
            links: only these links (default: every link with collision geoms).
            cutoff: skip pairs whose bounding spheres are farther apart than this (metres).

        Returns:
            DistanceResult over the chosen links: distance (..., M) metres, negative inside.
        """
        T, lead = self._check_links(link_poses)
        names = [n for n in self.link_names if self.geoms[n]] if links is None else list(links)
        for n in names:
            if n not in self._index:
                raise UnknownNameError("link", n, self.link_names)
        T_obj = _object_poses(T_world_obj, T.shape[0])
        req = _request()
        dist = np.empty((T.shape[0], len(names)))
        ph = np.empty((T.shape[0], len(names), 3))
        po = np.empty((T.shape[0], len(names), 3))
        sel = [gi for n in names for gi in self._link_geoms.get(self._index[n], [])]
        slot_of_link = {self._index[n]: k for k, n in enumerate(names)}
        geoms = [self._geom_shape[gi] for gi in sel]
        slots = np.array([slot_of_link[int(self._geom_link[gi])] for gi in sel], dtype=int)
        for bi in range(T.shape[0]):
            T_geoms = T[bi, self._geom_link[sel]] @ self._geom_T[sel]
            lower = _object_lower_bounds(T_geoms[:, :3, 3], self._geom_radius[sel], obj, T_obj[bi])
            pairs = _candidates(lower, cutoff)
            T_pieces = np.broadcast_to(T_obj[bi], (len(obj), 4, 4))
            dist[bi], ph[bi], po[bi] = _query_pairs(
                geoms, T_geoms, obj.pieces, T_pieces, pairs, slots[pairs[:, 0]], len(names), req
            )
        m = len(names)
        return DistanceResult(dist.reshape(*lead, m), ph.reshape(*lead, m, 3), po.reshape(*lead, m, 3), names)

    def self_collision(self, link_poses: np.ndarray, *, cutoff: float | None = 0.0) -> SelfCollisionResult:
        """Signed distances between non-adjacent links (parent-child and excluded pairs skipped).

        Args:
            link_poses: (..., L, 4, 4) link poses in ``link_names`` order (any common frame).
            cutoff: skip geom pairs whose bounding spheres are farther apart than this (metres);
                the default 0 queries only pairs that may touch, the rest report +inf. None
                computes every distance.

        Returns:
            SelfCollisionResult over ``self_pairs``; ``.depth`` / ``.max_depth`` give penetration.
        """
        T, lead = self._check_links(link_poses)
        req = _request()
        n_pairs = len(self.self_pairs)
        dist = np.empty((T.shape[0], n_pairs))
        pa = np.empty((T.shape[0], n_pairs, 3))
        pb = np.empty((T.shape[0], n_pairs, 3))
        for bi in range(T.shape[0]):
            T_geoms = T[bi, self._geom_link] @ self._geom_T
            centres = T_geoms[:, :3, 3]
            lower = (
                np.linalg.norm(centres[self._pair_ga] - centres[self._pair_gb], axis=-1)
                - self._geom_radius[self._pair_ga]
                - self._geom_radius[self._pair_gb]
            )
            todo = np.flatnonzero(lower <= cutoff) if cutoff is not None else np.arange(len(lower))
            pairs = np.stack([self._pair_ga[todo], self._pair_gb[todo]], axis=1).reshape(-1, 2)
            dist[bi], pa[bi], pb[bi] = _query_pairs(
                self._geom_shape,
                T_geoms,
                self._geom_shape,
                T_geoms,
                pairs,
                self._pair_owner[todo],
                n_pairs,
                req,
            )
        return SelfCollisionResult(
            list(self.self_pairs),
            dist.reshape(*lead, n_pairs),
            pa.reshape(*lead, n_pairs, 3),
            pb.reshape(*lead, n_pairs, 3),
        )

    def geom_count(self) -> dict[str, int]:
        """Number of collision geoms per link."""
        return {n: len(g) for n, g in self.geoms.items()}


def _in_subtree(model: mujoco.MjModel, body: int, root_id: int) -> bool:
    while body > 0:
        if body == root_id:
            return True
        body = int(model.body_parentid[body])
    return False


def _ensure_collision_geoms(hand: HandCollision) -> None:
    """Raise when the hand has no collision geometry at all (a model with only visual geoms)."""
    if not any(hand.geoms.values()):
        raise HandDescriptionError(
            "the hand model has no collision geoms (every geom has contype = conaffinity = 0)",
            "give the collision geoms a non-zero contype/conaffinity",
        )
