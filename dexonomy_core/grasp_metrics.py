"""Per-grasp contact metrics from the real collision geometry (docs/protocol.md: CLN, CDC, PD, SPD).

Evaluated at the grasp pose with coal signed distances between every hand link's collision
geoms and the object's convex pieces, and between non-adjacent hand links; aggregated over
successful grasps by :mod:`dexonomy_core.dataset` with the definitions of
:mod:`dexonomy_core.metrics`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core import metrics

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand


class GraspMetricsEvaluator:
    """Computes the contact metrics of grasps of one hand.

    Args:
        hand: the loaded hand.
    """

    def __init__(self, hand: LoadedHand) -> None:
        from dexonomy_core.hand.collision import HandCollision

        self.hand = hand
        self.kinematics = hand.kinematics
        self.collision = HandCollision.from_loaded_hand(hand, self.kinematics.link_names)
        self.fingers = {f.name: list(f.links) for f in hand.description.fingers}
        self._objects: dict[tuple[str, float], Any] = {}

    def object(self, key: tuple[str, float], pieces: Sequence[np.ndarray]) -> Any:
        """The coal object of convex pieces already scaled to metres (cached by key)."""
        from dexonomy_core.hand.collision import ConvexObject

        if key not in self._objects:
            self._objects[key] = ConvexObject.from_pieces(list(pieces))
        return self._objects[key]

    def evaluate(
        self, root_pose: np.ndarray, q: np.ndarray, T_world_obj: np.ndarray, obj: Any
    ) -> dict[str, float]:
        """Metrics of one grasp pose.

        Args:
            root_pose: (7,) hand root pose in the world, m + quat w,x,y,z.
            q: (n,) hand joints in MuJoCo order, radians.
            T_world_obj: (7,) object pose in the world.
            obj: the object from :meth:`object`.

        Returns:
            ``cln``, ``cdc_mm``, ``pd_mm``, ``spd_mm`` and ``min_distance_mm``.
        """
        from dexonomy_core.so3 import pose_to_matrix

        poses = self.kinematics.link_poses(np.asarray(q, float)[None], np.asarray(root_pose, float)[None])[0]
        dist = self.collision.signed_distance_links_object(
            poses, obj, pose_to_matrix(np.asarray(T_world_obj, float))
        )
        names = list(dist.names)
        d = np.asarray(dist.distance, float).reshape(-1)
        by_link = dict(zip(names, d, strict=True))
        finger_min = [
            min(by_link[link] for link in links if link in by_link)
            for links in self.fingers.values()
            if any(link in by_link for link in links)
        ]
        selfc = self.collision.self_collision(poses)
        return {
            "cln": float(metrics.contact_link_number(d)),
            "cdc_mm": metrics.contact_distance_consistency_mm(finger_min),
            "pd_mm": metrics.penetration_depth_mm(d),
            "spd_mm": metrics.self_penetration_depth_mm(np.asarray(selfc.distance, float).reshape(-1)),
            "min_distance_mm": float(d.min() * 1000.0),
        }
