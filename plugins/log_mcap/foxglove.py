"""Foxglove-compatible JSON messages (``foxglove.FrameTransform``, ``foxglove.SceneUpdate``).

Foxglove recognises a JSON channel by its schema *name*; the JSON schemas here describe the
fields this sink writes (a subset of Foxglove's: time, pose, frame ids, spheres, cubes, arrows,
texts, metadata). Poses come in as ``(7,)`` position + quaternion w,x,y,z and are written with
Foxglove's quaternion field names ``{x, y, z, w}``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

FRAME_TRANSFORM = "foxglove.FrameTransform"
SCENE_UPDATE = "foxglove.SceneUpdate"


# ---------------------------------------------------------------------- schemas


def _num() -> dict[str, Any]:
    return {"type": "number"}


def _xyz(extra: Sequence[str] = ()) -> dict[str, Any]:
    keys = ["x", "y", "z", *extra]
    return {"type": "object", "properties": {k: _num() for k in keys}, "required": keys}


_TIME = {
    "type": "object",
    "title": "time",
    "properties": {"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0}},
    "required": ["sec", "nsec"],
}
_POSE = {
    "type": "object",
    "properties": {"position": _xyz(), "orientation": _xyz(["w"])},
    "required": ["position", "orientation"],
}
_COLOR = {
    "type": "object",
    "properties": {k: _num() for k in "rgba"},
    "required": list("rgba"),
}
_SHAPE = {
    "type": "object",
    "properties": {"pose": _POSE, "size": _xyz(), "color": _COLOR},
    "required": ["pose", "size", "color"],
}
_ARROW = {
    "type": "object",
    "properties": {
        "pose": _POSE,
        "shaft_length": _num(),
        "shaft_diameter": _num(),
        "head_length": _num(),
        "head_diameter": _num(),
        "color": _COLOR,
    },
}
_TEXT = {
    "type": "object",
    "properties": {
        "pose": _POSE,
        "billboard": {"type": "boolean"},
        "font_size": _num(),
        "scale_invariant": {"type": "boolean"},
        "color": _COLOR,
        "text": {"type": "string"},
    },
}
_ENTITY = {
    "type": "object",
    "title": "foxglove.SceneEntity",
    "properties": {
        "timestamp": _TIME,
        "frame_id": {"type": "string"},
        "id": {"type": "string"},
        "lifetime": _TIME,
        "frame_locked": {"type": "boolean"},
        "metadata": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {"key": {"type": "string"}, "value": {"type": "string"}},
                "required": ["key", "value"],
            },
        },
        "arrows": {"type": "array", "items": _ARROW},
        "cubes": {"type": "array", "items": _SHAPE},
        "spheres": {"type": "array", "items": _SHAPE},
        "cylinders": {"type": "array", "items": {"type": "object"}},
        "lines": {"type": "array", "items": {"type": "object"}},
        "triangles": {"type": "array", "items": {"type": "object"}},
        "texts": {"type": "array", "items": _TEXT},
        "models": {"type": "array", "items": {"type": "object"}},
    },
    "required": ["timestamp", "frame_id", "id"],
}

FRAME_TRANSFORM_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": FRAME_TRANSFORM,
    "description": "A transform between two reference frames in 3D space",
    "type": "object",
    "properties": {
        "timestamp": _TIME,
        "parent_frame_id": {"type": "string"},
        "child_frame_id": {"type": "string"},
        "translation": _xyz(),
        "rotation": _xyz(["w"]),
    },
    "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"],
}

SCENE_UPDATE_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": SCENE_UPDATE,
    "description": "An update to the entities displayed in a 3D scene",
    "type": "object",
    "properties": {
        "deletions": {"type": "array", "items": {"type": "object"}},
        "entities": {"type": "array", "items": _ENTITY},
    },
    "required": ["deletions", "entities"],
}


# ---------------------------------------------------------------------- builders


def timestamp(ns: int) -> dict[str, int]:
    """Foxglove time from integer nanoseconds."""
    return {"sec": int(ns // 1_000_000_000), "nsec": int(ns % 1_000_000_000)}


def pose(T: np.ndarray) -> dict[str, Any]:
    """Foxglove Pose from a (7,) position + quaternion w,x,y,z."""
    T = np.asarray(T, dtype=np.float64)
    return {
        "position": {"x": float(T[0]), "y": float(T[1]), "z": float(T[2])},
        "orientation": {"x": float(T[4]), "y": float(T[5]), "z": float(T[6]), "w": float(T[3])},
    }


def frame_transform(ns: int, parent: str, child: str, T_parent_child: np.ndarray) -> dict[str, Any]:
    """A ``foxglove.FrameTransform``: the pose of ``child`` in ``parent``."""
    p = pose(T_parent_child)
    return {
        "timestamp": timestamp(ns),
        "parent_frame_id": parent,
        "child_frame_id": child,
        "translation": p["position"],
        "rotation": p["orientation"],
    }


def color(r: float, g: float, b: float, a: float = 1.0) -> dict[str, float]:
    return {"r": r, "g": g, "b": b, "a": a}


_IDENTITY = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])


def sphere(center: np.ndarray, diameter: float, rgba: dict[str, float]) -> dict[str, Any]:
    T = _IDENTITY.copy()
    T[:3] = center
    return {"pose": pose(T), "size": {"x": diameter, "y": diameter, "z": diameter}, "color": rgba}


def cube(size: Sequence[float], rgba: dict[str, float], T: np.ndarray = _IDENTITY) -> dict[str, Any]:
    return {"pose": pose(T), "size": {"x": size[0], "y": size[1], "z": size[2]}, "color": rgba}


def entity(
    ns: int,
    frame_id: str,
    entity_id: str,
    *,
    metadata: dict[str, str] | None = None,
    spheres: list[dict[str, Any]] | None = None,
    cubes: list[dict[str, Any]] | None = None,
    texts: list[dict[str, Any]] | None = None,
) -> dict[str, Any]:
    """A ``foxglove.SceneEntity`` that follows its frame (``frame_locked``) and never expires."""
    return {
        "timestamp": timestamp(ns),
        "frame_id": frame_id,
        "id": entity_id,
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": True,
        "metadata": [{"key": k, "value": v} for k, v in (metadata or {}).items()],
        "arrows": [],
        "cubes": cubes or [],
        "spheres": spheres or [],
        "cylinders": [],
        "lines": [],
        "triangles": [],
        "texts": texts or [],
        "models": [],
    }


def text(label: str, ns_pose: np.ndarray = _IDENTITY) -> dict[str, Any]:
    return {
        "pose": pose(ns_pose),
        "billboard": True,
        "font_size": 12.0,
        "scale_invariant": True,
        "color": color(1.0, 1.0, 1.0),
        "text": label,
    }
