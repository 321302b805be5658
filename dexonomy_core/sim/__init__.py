"""Shared MuJoCo scene building: one hand plus one object made of convex pieces.

Used by the refinement and validation stages. Importing this package is cheap; MuJoCo is
imported inside the functions that need it.

Example::

    from dexonomy_core.hand import load_hand
    from dexonomy_core.sim import build_scene, load_convex_pieces

    hand = load_hand("allegro")
    pieces = load_convex_pieces("objects/box", scale=0.05)   # metres, object frame
    scene = build_scene(hand, pieces)                        # mocap root, free 0.1 kg object
    data = scene.make_data()
    scene.set_object_pose(data, [0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0])
"""

from __future__ import annotations

from dexonomy_core.sim.scene import (
    FRICTION_PRESETS,
    ContactOptions,
    Scene,
    SolverOptions,
    build_scene,
    friction_preset,
    load_convex_pieces,
)

__all__ = [
    "FRICTION_PRESETS",
    "ContactOptions",
    "Scene",
    "SolverOptions",
    "build_scene",
    "friction_preset",
    "load_convex_pieces",
]
