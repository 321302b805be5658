"""Joints a hand moves together: what a person sets, and what follows.

Two kinds, both read from the loaded MuJoCo model:

* **equality** — a joint equality constraint (a URDF mimic joint, the Inspire's linkages):
  ``follower = c0 + c1 * driver + c2 * driver**2 + ...``.
* **tendon** — one actuator drives two joints through a fixed tendon (Shadow's J1 + J2 of each
  finger). The hand holds only their sum; templates keep the two equal, as the hand's own
  coupling and BODex's Shadow data have them, so the follower equals the driver.

An authoring tool shows a control per :func:`driving_joints` entry and fills the followers
with :func:`coupled`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand


@dataclass(frozen=True)
class JointCoupling:
    """``follower = sum(polycoef[i] * driver**i)`` (radians, or metres for prismatic joints)."""

    follower: str
    driver: str
    polycoef: tuple[float, ...]
    kind: Literal["equality", "tendon"]

    def follow(self, driver_value: float) -> float:
        return float(sum(c * driver_value**i for i, c in enumerate(self.polycoef)))


def joint_couplings(hand: LoadedHand) -> list[JointCoupling]:
    """The couplings of a hand's model, equality constraints first (cached on the hand)."""
    import mujoco

    cached = hand._cache.get("joint_couplings")
    if cached is not None:
        return list(cached)
    m = hand.model
    out: list[JointCoupling] = []
    for e in range(m.neq):
        if m.eq_type[e] == mujoco.mjtEq.mjEQ_JOINT and m.eq_obj2id[e] >= 0:
            coef = tuple(float(c) for c in m.eq_data[e][:5])
            out.append(
                JointCoupling(m.joint(m.eq_obj1id[e]).name, m.joint(m.eq_obj2id[e]).name, coef, "equality")
            )
    followers = {c.follower for c in out}
    for a in range(m.nu):
        if m.actuator_trntype[a] != mujoco.mjtTrn.mjTRN_TENDON:
            continue
        t = m.actuator_trnid[a, 0]
        adr, num = m.tendon_adr[t], m.tendon_num[t]
        joints = [
            int(m.wrap_objid[adr + k])
            for k in range(num)
            if m.wrap_type[adr + k] == mujoco.mjtWrap.mjWRAP_JOINT
        ]
        if len(joints) == 2 and m.joint(joints[1]).name not in followers:
            out.append(JointCoupling(m.joint(joints[1]).name, m.joint(joints[0]).name, (0.0, 1.0), "tendon"))
    hand._cache["joint_couplings"] = tuple(out)
    return out


def driving_joints(hand: LoadedHand) -> list[str]:
    """The hand's joints a person sets, in model order: every joint but the followers."""
    followers = {c.follower for c in joint_couplings(hand)}
    return [j for j in hand.joint_names if j not in followers]


def coupled(hand: LoadedHand, joints: Mapping[str, float]) -> dict[str, float]:
    """``joints`` with every follower recomputed from its driver (drivers absent are left out)."""
    out = {k: float(v) for k, v in joints.items()}
    for c in joint_couplings(hand):
        if c.driver in out:
            out[c.follower] = c.follow(out[c.driver])
    return out
