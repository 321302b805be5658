"""Hands: the declarative description, loading the modified MuJoCo model, and checks.

Public entry points::

    from dexonomy_core.hand import load_hand, LoadedHand, HandDescription
    hand = load_hand("allegro")     # a registered name, or a path to a hand.yaml

Importing this package is light (pydantic only); MuJoCo is imported when a hand is loaded.
Kinematics (Pinocchio) and collision (coal) live in ``dexonomy_core.hand.kinematics`` and
``dexonomy_core.hand.collision``.
"""

from __future__ import annotations

from dexonomy_core.hand.loader import LoadedHand, build_hand, load_hand, read_description, resolve_hand_path
from dexonomy_core.hand.schema import SCHEMA_VERSION, Finger, HandDescription, Keypoint

__all__ = [
    "SCHEMA_VERSION",
    "Finger",
    "HandDescription",
    "Keypoint",
    "LoadedHand",
    "build_hand",
    "load_hand",
    "read_description",
    "resolve_hand_path",
]
