"""A hand, an object and contact markers drawn in a viser scene, and the points a click picks.

Frames and units: the scene's world frame is the frame the caller poses things in (the
annotation app uses the object frame, metres); hand poses are (7,) root poses (m, quat
w,x,y,z) and joint angles in radians.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import trimesh

    from dexonomy_core.hand import LoadedHand

HAND_RGB = (170, 172, 180)
OBJECT_RGB = (70, 130, 210)
CONTACT_RGB = (230, 30, 30)
CLICK_RGB = (250, 190, 20)


def _geom_mesh(model: Any, g: int) -> tuple[np.ndarray, np.ndarray] | None:
    """Vertices (geom frame, m) and faces of one MuJoCo geom; None for planes and height fields."""
    import mujoco
    import trimesh

    t, size = int(model.geom_type[g]), model.geom_size[g]
    G = mujoco.mjtGeom
    if t == G.mjGEOM_MESH:
        mid = int(model.geom_dataid[g])
        v0, nv = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
        f0, nf = int(model.mesh_faceadr[mid]), int(model.mesh_facenum[mid])
        return np.array(model.mesh_vert[v0 : v0 + nv], float), np.array(
            model.mesh_face[f0 : f0 + nf], np.int32
        )
    if t == G.mjGEOM_SPHERE:
        m = trimesh.creation.icosphere(subdivisions=2, radius=float(size[0]))
    elif t == G.mjGEOM_CAPSULE:
        m = trimesh.creation.capsule(height=2 * float(size[1]), radius=float(size[0]), count=[12, 12])
    elif t == G.mjGEOM_CYLINDER:
        m = trimesh.creation.cylinder(radius=float(size[0]), height=2 * float(size[1]), sections=16)
    elif t == G.mjGEOM_BOX:
        m = trimesh.creation.box(extents=2 * np.asarray(size, float))
    elif t == G.mjGEOM_ELLIPSOID:
        m = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        m.apply_scale(np.asarray(size, float))
    else:
        return None
    return np.asarray(m.vertices, float), np.asarray(m.faces, np.int32)


@dataclass
class LinkPick:
    """A point a click put on a hand link: the link, the point in its frame and in the world."""

    link: str
    point_link: np.ndarray
    point_world: np.ndarray


class HandDrawing:
    """The hand's visual meshes in a viser scene, posed by root pose and joints.

    Args:
        server: the viser server.
        hand: the loaded hand.
        name: scene-node prefix.
        color: RGB 0-255.
        opacity: 1 opaque.
    """

    def __init__(
        self,
        server: Any,
        hand: LoadedHand,
        name: str = "/hand",
        color: tuple[int, int, int] = HAND_RGB,
        opacity: float = 1.0,
    ) -> None:
        import mujoco

        from dexonomy_core.render.scene import visual_geom_ids

        self.server, self.hand, self.name = server, hand, name
        self.model = hand.model
        self.data = mujoco.MjData(self.model)
        self._handles: dict[int, Any] = {}
        visual = sorted(visual_geom_ids(self.model))
        self._meshes = {g: mesh for g in visual if (mesh := _geom_mesh(self.model, g)) is not None}
        m = self.model
        self._collides = np.array([bool(m.geom_contype[g] or m.geom_conaffinity[g]) for g in range(m.ngeom)])
        self._collision_groups = np.zeros(6, np.uint8)
        self._collision_groups[[int(x) for x in set(m.geom_group[self._collides]) if x < 6]] = 1
        for g, (v, f) in self._meshes.items():
            self._handles[g] = server.scene.add_mesh_simple(
                f"{name}/geom{g}", vertices=v.astype(np.float32), faces=f, color=color, opacity=opacity
            )
        self.set_pose(np.array([0, 0, 0, 1, 0, 0, 0], float), {})

    def set_pose(self, root_pose: np.ndarray, joints: Mapping[str, float]) -> None:
        """Pose the hand: ``root_pose`` (7,) of its root body in the scene, ``joints`` by name
        (absent joints stay at the model's reference)."""
        import mujoco

        m, d = self.model, self.data
        d.qpos[:] = m.qpos0
        d.qpos[:7] = np.asarray(root_pose, float)
        for j, value in joints.items():
            d.qpos[m.jnt_qposadr[m.joint(j).id]] = float(value)
        mujoco.mj_kinematics(m, d)
        quat = np.zeros(4)
        with self.server.atomic():
            for g, handle in self._handles.items():
                mujoco.mju_mat2Quat(quat, d.geom_xmat[g])
                handle.position = tuple(float(x) for x in d.geom_xpos[g])
                handle.wxyz = tuple(float(x) for x in quat)

    @property
    def visible(self) -> bool:
        return all(h.visible for h in self._handles.values())

    @visible.setter
    def visible(self, value: bool) -> None:
        for h in self._handles.values():
            h.visible = value

    def pick_link(self, origin: Sequence[float], direction: Sequence[float]) -> LinkPick | None:
        """The first collision surface of the hand (at its last pose) along a ray, as a point on
        its link; None if the ray misses the hand."""
        import mujoco

        m, d = self.model, self.data
        collide, groups = self._collides, self._collision_groups
        vec = np.asarray(direction, float)
        vec = vec / np.linalg.norm(vec)
        pnt = np.asarray(origin, float)
        geomid = np.array([-1], np.int32)
        dist = mujoco.mj_ray(m, d, pnt, vec, groups, 1, -1, geomid)
        # a hit on a visual-only geom of a collision group is skipped by restarting past it
        while geomid[0] >= 0 and not collide[geomid[0]]:
            pnt = pnt + (dist + 1e-6) * vec
            dist = mujoco.mj_ray(m, d, pnt, vec, groups, 1, -1, geomid)
        if geomid[0] < 0:
            return None
        world = pnt + dist * vec
        body = int(m.geom_bodyid[geomid[0]])
        R, t = d.xmat[body].reshape(3, 3), d.xpos[body]
        return LinkPick(m.body(body).name, R.T @ (world - t), world)

    def bounds(self) -> tuple[np.ndarray, float]:
        """Centre and radius (m) of the drawn geoms' vertices at the hand's last pose."""
        pts = np.concatenate(
            [
                v @ self.data.geom_xmat[g].reshape(3, 3).T + self.data.geom_xpos[g]
                for g, (v, _) in self._meshes.items()
            ]
        )
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return (lo + hi) / 2, float(np.linalg.norm(hi - lo) / 2)

    def link_to_world(self, link: str, point_link: np.ndarray) -> np.ndarray:
        """A link-frame point in the scene, at the hand's last pose."""
        b = self.model.body(link).id
        return self.data.xmat[b].reshape(3, 3) @ np.asarray(point_link, float) + self.data.xpos[b]

    def link_rotation(self, link: str) -> np.ndarray:
        return np.array(self.data.xmat[self.model.body(link).id]).reshape(3, 3)

    def remove(self) -> None:
        for h in self._handles.values():
            h.remove()
        self._handles.clear()


def ray_hit(mesh: trimesh.Trimesh, origin: Sequence[float], direction: Sequence[float]) -> np.ndarray | None:
    """The first point where a ray meets a mesh, or None."""
    locations, _rays, _ = mesh.ray.intersects_location(
        np.asarray([origin], float), np.asarray([direction], float), multiple_hits=True
    )
    if len(locations) == 0:
        return None
    d = np.linalg.norm(locations - np.asarray(origin, float), axis=1)
    return np.asarray(locations[int(np.argmin(d))], float)


class Markers:
    """Small spheres (and normal arrows) under one scene node, replaced as a set."""

    def __init__(self, server: Any, name: str) -> None:
        self.server, self.name = server, name
        self._handles: list[Any] = []

    def show(
        self,
        points: Sequence[np.ndarray],
        normals: Sequence[np.ndarray] | None = None,
        *,
        radius: float = 0.003,
        color: tuple[int, int, int] = CONTACT_RGB,
        length: float = 0.02,
    ) -> None:
        self.clear()
        for i, p in enumerate(points):
            self._handles.append(
                self.server.scene.add_icosphere(
                    f"{self.name}/p{i}", radius=radius, color=color, position=tuple(float(x) for x in p)
                )
            )
        if normals is not None and len(points):
            starts = np.asarray(points, float)
            ends = starts + length * np.asarray(normals, float)
            segments = np.stack([starts, ends], axis=1).astype(np.float32)
            self._handles.append(
                self.server.scene.add_line_segments(
                    f"{self.name}/normals",
                    points=segments,
                    colors=color,
                    thickness=3.0,
                    thickness_units="screen",
                )
            )

    def clear(self) -> None:
        for h in self._handles:
            h.remove()
        self._handles.clear()
