"""The collision geometry of a hand: one model for every query outside the simulator.

Each link's collision geometry (MuJoCo geoms with a non-zero ``contype`` or ``conaffinity``) is
a union of convex shapes in the link frame (:class:`LinkGeometry` of :class:`ConvexShape`). A
shape answers point queries with an exact signed distance (metres, negative inside: analytic for
spheres, capsules, cylinders and boxes, the convex hull for meshes, what MuJoCo collides; a
scaled sphere for ellipsoids, approximate) and gives the same shape as a coal object
(:attr:`ConvexShape.geometry`) for pairwise distances (:mod:`dexonomy_core.hand.collision`).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dexonomy_core.errors import UnknownNameError
from dexonomy_core.so3 import quat_to_matrix


def _closest_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Distances (K, T) from points p (K,3) to triangles (T,3) each (Ericson's region tests)."""
    p = p[:, None, :]
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
    bp = p - b
    d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
    cp = p - c
    d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
        q = a + ab * v[..., None] + ac * w[..., None]  # interior
        # Edge regions.
        t_ab = np.clip(d1 / np.where(d1 - d3 != 0, d1 - d3, 1), 0, 1)
        t_ac = np.clip(d2 / np.where(d2 - d6 != 0, d2 - d6, 1), 0, 1)
        t_bc = np.clip((d4 - d3) / np.where((d4 - d3) + (d5 - d6) != 0, (d4 - d3) + (d5 - d6), 1), 0, 1)
    q = np.where(((vc <= 0) & (d1 >= 0) & (d3 <= 0))[..., None], a + ab * t_ab[..., None], q)
    q = np.where(((vb <= 0) & (d2 >= 0) & (d6 <= 0))[..., None], a + ac * t_ac[..., None], q)
    q = np.where(((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0))[..., None], b + (c - b) * t_bc[..., None], q)
    q = np.where(((d1 <= 0) & (d2 <= 0))[..., None], np.broadcast_to(a, q.shape), q)
    q = np.where(((d3 >= 0) & (d4 <= d3))[..., None], np.broadcast_to(b, q.shape), q)
    q = np.where(((d6 >= 0) & (d5 <= d6))[..., None], np.broadcast_to(c, q.shape), q)
    dist: np.ndarray = np.linalg.norm(p - q, axis=-1)
    return dist


@dataclass
class ConvexShape:
    """One collision geom: its type, size and pose in the link frame.

    Attributes:
        name: geom name (or ``geom<id>``).
        kind: ``sphere`` | ``capsule`` | ``cylinder`` | ``box`` | ``ellipsoid`` | ``mesh``.
        size: MuJoCo geom size (3,).
        rot: (3, 3) rotation geom -> link.
        pos: (3,) geom origin in the link frame, metres.
        hull_eq: for meshes, (F, 4) outward hull planes ``n . x + d`` in the geom frame.
        hull_tri: for meshes, (F, 3, 3) hull triangles in the geom frame.
        hull_volume: for meshes, the hull's volume, m³.
        vertices: for meshes, (V, 3) the mesh vertices in the geom frame.
        geom_id: MuJoCo geom id (-1 when not from a MuJoCo model).
    """

    name: str
    kind: str
    size: np.ndarray
    rot: np.ndarray
    pos: np.ndarray
    hull_eq: np.ndarray | None = None
    hull_tri: np.ndarray | None = None
    hull_volume: float = 0.0
    vertices: np.ndarray | None = None
    geom_id: int = -1
    _coal: Any = field(default=None, repr=False, compare=False)

    @property
    def T_link_geom(self) -> np.ndarray:
        """(4, 4) pose of the geom frame in its link frame."""
        T = np.eye(4)
        T[:3, :3] = self.rot
        T[:3, 3] = self.pos
        return T

    @property
    def radius(self) -> float:
        """Bounding-sphere radius about the geom frame origin, metres."""
        s = self.size
        if self.kind == "sphere":
            return float(s[0])
        if self.kind == "capsule":
            return float(s[0] + s[1])
        if self.kind == "cylinder":
            return float(np.hypot(s[0], s[1]))
        if self.kind == "box":
            return float(np.linalg.norm(s))
        if self.kind == "ellipsoid":
            return float(s.max())
        assert self.vertices is not None
        return float(np.linalg.norm(self.vertices, axis=1).max())

    @property
    def geometry(self) -> Any:
        """The same shape as a coal collision object in its geom frame (built on first use)."""
        if self._coal is None:
            import coal

            s = self.size
            if self.kind == "sphere":
                shape = coal.Sphere(s[0])
            elif self.kind == "capsule":
                shape = coal.Capsule(s[0], 2 * s[1])
            elif self.kind == "cylinder":
                shape = coal.Cylinder(s[0], 2 * s[1])
            elif self.kind == "box":
                shape = coal.Box(*(2 * s))
            elif self.kind == "ellipsoid":
                shape = coal.Ellipsoid(*s)
            else:
                points = coal.StdVec_Vec3s()
                assert self.vertices is not None
                for p in np.asarray(self.vertices, dtype=np.float64):
                    points.append(p)
                shape = coal.Convex.convexHull(points, False, None)
            self._coal = shape
        return self._coal

    def to_local(self, p_link: np.ndarray) -> np.ndarray:
        return (np.asarray(p_link, float) - self.pos) @ self.rot

    def sdf(self, p_link: np.ndarray) -> np.ndarray:
        """Signed distance (K,) metres of points (K, 3) given in the link frame."""
        p = self.to_local(np.atleast_2d(p_link))
        s = self.size
        if self.kind == "sphere":
            out = np.linalg.norm(p, axis=1) - s[0]
        elif self.kind == "capsule":
            z = np.clip(p[:, 2], -s[1], s[1])
            out = np.linalg.norm(p - np.stack([0 * z, 0 * z, z], 1), axis=1) - s[0]
        elif self.kind == "cylinder":
            d = np.stack([np.linalg.norm(p[:, :2], axis=1) - s[0], np.abs(p[:, 2]) - s[1]], 1)
            out = np.minimum(d.max(1), 0) + np.linalg.norm(np.maximum(d, 0), axis=1)
        elif self.kind == "box":
            q = np.abs(p) - s
            out = np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(1), 0)
        elif self.kind == "ellipsoid":
            out = (np.linalg.norm(p / s, axis=1) - 1.0) * s.min()
        elif self.kind == "mesh":
            assert self.hull_eq is not None and self.hull_tri is not None
            plane = p @ self.hull_eq[:, :3].T + self.hull_eq[:, 3]
            inside = plane.max(1)
            out = inside.copy()
            outside = inside > 0
            if outside.any():
                tri = self.hull_tri
                dist = _closest_on_triangles(p[outside], tri[:, 0], tri[:, 1], tri[:, 2])
                out[outside] = dist.min(1)
        else:  # plane, hfield, sdf plugins: not part of a hand's convex geometry
            out = np.full(len(p), np.inf)
        return np.asarray(out, dtype=float)

    def volume(self) -> float:
        """Volume, m^3 (the hull's for meshes)."""
        s = self.size
        if self.kind == "sphere":
            return float(4 / 3 * np.pi * s[0] ** 3)
        if self.kind == "capsule":
            return float(np.pi * s[0] ** 2 * 2 * s[1] + 4 / 3 * np.pi * s[0] ** 3)
        if self.kind == "cylinder":
            return float(np.pi * s[0] ** 2 * 2 * s[1])
        if self.kind == "box":
            return float(8 * s[0] * s[1] * s[2])
        if self.kind == "ellipsoid":
            return float(4 / 3 * np.pi * s[0] * s[1] * s[2])
        return self.hull_volume

    def centre_and_axis(self) -> tuple[np.ndarray, np.ndarray]:
        """A central point and the long axis, both in the link frame."""
        if self.kind in ("capsule", "cylinder", "sphere"):
            axis_local = np.array([0.0, 0.0, 1.0])
            centre_local = np.zeros(3)
        elif self.kind in ("box", "ellipsoid"):
            axis_local = np.eye(3)[int(np.argmax(self.size))]
            centre_local = np.zeros(3)
        else:
            assert self.hull_tri is not None
            verts = self.hull_tri.reshape(-1, 3)
            centre_local = verts.mean(0)
            _, _, vt = np.linalg.svd(verts - centre_local, full_matrices=False)
            axis_local = vt[0]
        return self.pos + self.rot @ centre_local, self.rot @ axis_local


_KINDS = {2: "sphere", 3: "capsule", 4: "ellipsoid", 5: "cylinder", 6: "box", 7: "mesh"}


@dataclass
class LinkGeometry:
    """The collision geometry of one link: a union of convex shapes, link frame (iterates over
    its shapes; false when it has none)."""

    link: str
    shapes: list[ConvexShape]

    def __iter__(self) -> Iterator[ConvexShape]:
        return iter(self.shapes)

    def __len__(self) -> int:
        return len(self.shapes)

    def sdf(self, p_link: np.ndarray) -> np.ndarray:
        """Signed distance (K,) metres to the union; +inf for a link without geometry."""
        p = np.atleast_2d(np.asarray(p_link, float))
        if not self.shapes:
            return np.full(len(p), np.inf)
        return np.min([s.sdf(p) for s in self.shapes], axis=0)

    def gradient(self, p_link: np.ndarray, eps: float = 1e-5) -> np.ndarray:
        """Unit outward direction (K, 3) of the SDF at points (K, 3) (central differences)."""
        p = np.atleast_2d(np.asarray(p_link, float))
        g = np.stack([(self.sdf(p + eps * e) - self.sdf(p - eps * e)) / (2 * eps) for e in np.eye(3)], 1)
        n = np.linalg.norm(g, axis=1, keepdims=True)
        result: np.ndarray = g / np.where(n > 0, n, 1)
        return result


def link_geometries(model: Any, link_names: Sequence[str] | None = None) -> dict[str, LinkGeometry]:
    """The collision geometry (link frame) of every body, or of ``link_names`` in that order.

    A collision geom is one with ``contype`` or ``conaffinity`` non-zero (visual geoms have
    both zero); planes, height fields and SDF geoms are skipped.

    Args:
        model: a compiled :class:`mujoco.MjModel`.
        link_names: the bodies to collect (default: every body).

    Raises:
        UnknownNameError: a name is not a body of the model.
    """
    from scipy.spatial import ConvexHull

    bodies = [model.body(b).name for b in range(model.nbody)]
    names = bodies if link_names is None else [str(n) for n in link_names]
    for name in names:
        if name not in bodies:
            raise UnknownNameError("body", name, bodies)
    out: dict[str, LinkGeometry] = {n: LinkGeometry(n, []) for n in names}
    for g in range(model.ngeom):
        owner = model.body(int(model.geom_bodyid[g])).name
        if owner not in out or not (model.geom_contype[g] or model.geom_conaffinity[g]):
            continue
        kind = _KINDS.get(int(model.geom_type[g]))
        if kind is None:
            continue
        shape = ConvexShape(
            name=model.geom(g).name or f"geom{g}",
            kind=kind,
            size=np.array(model.geom_size[g], float),
            rot=quat_to_matrix(model.geom_quat[g]),
            pos=np.array(model.geom_pos[g], float),
            geom_id=g,
        )
        if kind == "mesh":
            mid = int(model.geom_dataid[g])
            adr, num = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
            verts = np.array(model.mesh_vert[adr : adr + num], float)
            hull = ConvexHull(verts)
            shape.hull_eq = hull.equations
            shape.hull_tri = verts[hull.simplices]
            shape.hull_volume = float(hull.volume)
            shape.vertices = verts
        out[owner].shapes.append(shape)
    return out
