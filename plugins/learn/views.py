"""Single-view partial point clouds of an object, as a depth camera sees it.

A pinhole camera on a sphere around the object looks at its centre; rays through a grid of
pixels meet the mesh (trimesh ray casting, Embree when installed) and the first hits are the
points the camera sees. Frames and units: points are in the prepared object's normalised frame
(that of ``mesh/simplified.obj``; multiply by the scale for metres); a camera pose is
``T_obj_cam`` (7,) — position and quaternion w, x, y, z of the camera in that frame, the
camera looking along its +z with +y down (OpenCV's convention).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class View:
    """One depth view: the points the camera saw and where it stood.

    Attributes:
        points: (P, 3) float32, object frame (normalised units), ``P`` fixed by resampling;
            all NaN when the camera saw nothing.
        T_obj_cam: (7,) float64 camera pose in the object frame (m-free: normalised units).
        seen: how many distinct surface points the rays hit before resampling.
    """

    points: np.ndarray
    T_obj_cam: np.ndarray
    seen: int


def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """(3, 3) rotation object <- camera for a camera at ``eye`` looking at ``target`` (+z
    forward, +y down, world +z as the up hint unless the view is vertical)."""
    z = target - eye
    z = z / np.linalg.norm(z)
    up = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.99 else np.array([0.0, 1.0, 0.0])
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


def render_views(
    vertices: np.ndarray,
    faces: np.ndarray,
    *,
    views: int = 8,
    points: int = 1024,
    pixels: int = 96,
    fov_deg: float = 40.0,
    distance: float = 3.0,
    seed: int = 0,
) -> list[View]:
    """``views`` partial point clouds of a mesh (normalised frame: its bounding-box diagonal is 2).

    Cameras stand at ``distance`` from the centre in directions drawn uniformly on the sphere
    (``seed``); each casts ``pixels`` x ``pixels`` rays over ``fov_deg``; the hits are resampled
    (with replacement when fewer) to ``points``.
    """
    import trimesh

    from dexonomy_core.so3 import matrix_to_quat

    mesh = trimesh.Trimesh(np.asarray(vertices, float), np.asarray(faces, np.int64), process=False)
    rng = np.random.default_rng(seed)
    half = np.tan(np.radians(fov_deg) / 2)
    u = np.linspace(-half, half, pixels)
    grid = np.stack(np.meshgrid(u, u), axis=-1).reshape(-1, 2)
    dirs_cam = np.concatenate([grid, np.ones((len(grid), 1))], axis=1)
    dirs_cam /= np.linalg.norm(dirs_cam, axis=1, keepdims=True)
    out = []
    for _ in range(views):
        d = rng.normal(size=3)
        eye = distance * d / np.linalg.norm(d)
        R = look_at(eye, np.zeros(3))
        rays = dirs_cam @ R.T
        hits, _, _ = mesh.ray.intersects_location(
            np.repeat(eye[None], len(rays), 0), rays, multiple_hits=False
        )
        pose = np.concatenate([eye, matrix_to_quat(R)])
        if len(hits) == 0:
            out.append(View(np.full((points, 3), np.nan, np.float32), pose, 0))
            continue
        pick = rng.choice(len(hits), points, replace=len(hits) < points)
        out.append(View(hits[pick].astype(np.float32), pose, len(hits)))
    return out
