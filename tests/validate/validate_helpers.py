"""Helpers of the validation tests (plain functions; fixtures live in conftest.py)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np


def box_vertices(size: float) -> np.ndarray:
    """(8, 3) corners of a cube of edge ``size`` metres centred at the origin."""
    h = size / 2
    return np.array([[x, y, z] for x in (-h, h) for y in (-h, h) for z in (-h, h)], dtype=np.float64)


def write_object_folder(root: Path, name: str, pieces_normalised: list[np.ndarray]) -> Path:
    """Write ``<root>/<name>/urdf/meshes/convex_piece_<k>.obj`` (docs/protocol.md layout) with trimesh."""
    import trimesh

    folder = root / name
    meshes = folder / "urdf" / "meshes"
    meshes.mkdir(parents=True, exist_ok=True)
    for k, verts in enumerate(pieces_normalised):
        trimesh.convex.convex_hull(verts).export(meshes / f"convex_piece_{k}.obj")
    return folder


ROOT_IDENTITY = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
ALLEGRO_OPEN = np.array([0, 0.1, 0.1, 0.1, 0, 0.1, 0.1, 0.1, 0, 0.1, 0.1, 0.1, 1.0, 0.1, 0.1, 0.1])
ALLEGRO_CLOSED = np.array([0, 1.6, 1.7, 1.6, 0, 1.6, 1.7, 1.6, 0, 1.6, 1.7, 1.6, 1.3, 1.1, 1.6, 1.7])


def allegro_box_grasp(
    hand, edge: float = 0.04, centre=(0.035, 0.0, -0.02), squeeze: float = 0.04, gap: float = 0.02
):
    """A real Allegro grasp of a cube, built in simulation (no hard-coded joint angles).

    The cube is held fixed in front of the palm while the fingers close compliantly (every
    step the actuator targets are the current joints plus 0.03 rad along the closing
    direction, so each finger stops on the cube with a light force); the joints it settles
    at are the contact pose. The grasp is ``gap`` rad more open (the fingers just off the cube,
    as refinement leaves them ~1 mm off the object); pre-grasp: 0.15 rad more open than the
    contact pose; squeeze: ``squeeze`` rad further closed.

    Returns:
        dict with ``pieces`` (list of (8, 3) vertices, m), ``obj_pose`` (7,), and
        ``pregrasp`` / ``grasp`` / ``squeeze`` (7 + 16,) hand vectors (root pose + joints).
    """
    import mujoco

    from dexonomy_core.sim import build_scene

    pieces = [box_vertices(edge)]
    fixed = build_scene(hand, pieces, object_free=False)
    m = fixed.model
    d = fixed.make_data()
    obj = np.array([*centre, 1.0, 0.0, 0.0, 0.0])
    closing = ALLEGRO_CLOSED - ALLEGRO_OPEN
    closing = closing / np.abs(closing).max()
    lo, hi = m.jnt_range[fixed.hand_qpos_adr].T
    fixed.set_hand(d, ROOT_IDENTITY, ALLEGRO_OPEN)
    fixed.set_object_pose(d, obj)
    for _ in range(400):
        q_now = d.qpos[fixed.hand_qpos_adr]
        d.ctrl[:] = fixed.actuator_targets(np.clip(q_now + 0.03 * closing, lo, hi))
        mujoco.mj_step(m, d)
    q_grasp = d.qpos[fixed.hand_qpos_adr].copy()
    return {
        "pieces": pieces,
        "obj_pose": obj,
        "pregrasp": np.concatenate([ROOT_IDENTITY, q_grasp - 0.15 * closing]),
        "grasp": np.concatenate([ROOT_IDENTITY, np.clip(q_grasp - gap * closing, lo, hi)]),
        "squeeze": np.concatenate([ROOT_IDENTITY, q_grasp + squeeze * closing]),
        "closing": closing,
    }


def refined_grasp(gid: str, g: dict, *, scale: float, object_id: str = "cube") -> Any:
    """A RefinedGrasp of an Allegro grasp dict (``obj_pose``, ``pregrasp``, ``grasp``, ``squeeze``)."""
    from dexonomy_core.records.grasp import HandPose, RefinedGrasp

    return RefinedGrasp(
        id=gid,
        hand="allegro",
        object_id=object_id,
        object_scale=scale,
        template="fingertip_test",
        grasp_type="fingertip",
        T_world_obj=g["obj_pose"],
        joint_names=tuple(f"{f}j{i}" for f in ("ff", "mf", "rf", "th") for i in range(4)),
        pregrasp=HandPose.from_qpos(g["pregrasp"]),
        grasp=HandPose.from_qpos(g["grasp"]),
        squeeze=HandPose.from_qpos(g["squeeze"]),
    )
