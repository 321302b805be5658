"""The DexGraspBench grasp-file format, defined once for the writer and the reader.

One file per grasp, ``np.save(path, dict)`` (a pickled dict, loaded with ``allow_pickle``),
under ``<root>/graspdata/<object>/<config>/<i>.npy``, with the keys of :data:`KEYS`:

=================  ========  ====================================================================
``obj_path``       str       the prepared object folder (``urdf/meshes/convex_piece_<k>.obj``)
``obj_scale``      float     metres per normalised unit
``obj_pose``       (7,)      object position (m) + quaternion w,x,y,z in the file's world
``pregrasp_qpos``  (7 + n,)  pose of the hand's **DexGraspBench root frame** in the file's world
``grasp_qpos``               (m + quat wxyz), then the n joints in MuJoCo order
``squeeze_qpos``
=================  ========  ====================================================================

**The root frame.** DexGraspBench attaches its hand file's ``<worldbody>`` to a new body and puts
the free joint on that body, so the 7 root numbers are the pose of the hand *file's world frame*,
not of the palm. The palm (our ``root_body``, whose world pose our records hold) sits inside that
frame at ``T_frame_root = hand.root_frame("dexgraspbench")``: the hand description's
``root_frames.dexgraspbench`` when declared (Shadow: DexGraspBench loads its own trimmed file),
else the root body's pose in the model file's world frame (Allegro, LEAP: the Menagerie files
DexGraspBench also uses). Hence ``T_world_file = T_world_root · T_frame_root⁻¹``.

The six test forces follow the file's world axes (``dexonomy_plugins.dexgraspbench.FORCE_FRAME``), as DexGraspBench applies
them. Checked against DexGraspBench at commit 1e7a5a6 (docs/protocol.md).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from dexonomy_core.so3 import pose_inverse, pose_multiply

FORMAT = "dexgraspbench"
"""The format's registry name, and its key in a hand description's ``root_frames``."""

KEYS = ("obj_path", "obj_scale", "obj_pose", "pregrasp_qpos", "grasp_qpos", "squeeze_qpos")
"""The keys of every grasp file, in this order (a reader ignores others)."""

POSE_LABELS = ("pregrasp", "grasp", "squeeze")
"""The three hand poses of a grasp, in protocol order (``<label>_qpos`` keys)."""


DEXGRASPBENCH_COMMIT = "1e7a5a6"
"""The DexGraspBench commit the conventions here were checked against."""


def config_dirname(scale: float) -> str:
    """The ``<config>`` folder of a scale: ``scale011`` for 0.11; ``scale_0.0850`` otherwise."""
    hundredths = scale * 100.0
    if abs(hundredths - round(hundredths)) < 1e-6:
        return f"scale{round(hundredths):03d}"
    return f"scale_{scale:.4f}"


class RootConvention:
    """Moves a hand's root pose between our records (the root body) and the files (the frame).

    Args:
        T_frame_root: (7,) the root body's pose in the DexGraspBench root frame (m, quat wxyz),
            usually ``hand.root_frame(FORMAT)``.
    """

    def __init__(self, T_frame_root: Any) -> None:
        self.T_frame_root = np.asarray(T_frame_root, dtype=np.float64).reshape(7)
        self.T_root_frame = pose_inverse(self.T_frame_root)

    @classmethod
    def of_hand(cls, hand: Any) -> RootConvention:
        """The convention of a :class:`~dexonomy_core.hand.LoadedHand`."""
        return cls(hand.root_frame(FORMAT))

    def to_file(self, qpos: Any) -> np.ndarray:
        """(7 + n,) root body pose + joints -> the file's root frame pose + joints."""
        q = np.asarray(qpos, dtype=np.float64)
        return np.concatenate([pose_multiply(q[:7], self.T_root_frame), q[7:]])

    def from_file(self, qpos: Any) -> np.ndarray:
        """(7 + n,) the file's root frame pose + joints -> root body pose + joints."""
        q = np.asarray(qpos, dtype=np.float64)
        return np.concatenate([pose_multiply(q[:7], self.T_frame_root), q[7:]])
