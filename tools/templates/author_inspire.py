"""Author the Inspire templates of the GRASP types its kinematics allow.

Maintenance script (not imported by the package). The Inspire hand has 12 joints but 6
actuators: thumb yaw and pitch, and one curl per finger; the thumb's intermediate and distal
joints and each finger's intermediate joint follow through MuJoCo equality constraints
(``q_coupled = c0 + c1 · q_actuated``, from the URDF mimic tags). Templates are therefore shaped
on the 6 actuated joints only and the coupled joints are derived from the model's own
``eq_data``, so every shipped joint vector satisfies the equality constraints exactly (to the
file's 6 decimals). The shaping engine is that of ``tools/templates/author_allegro.py``; a
template is written to ``taxonomy/templates/inspire/<slug>.yaml`` only if it passes
``check_template``, its contacts lie on the virtual object and can hold it.

    python tools/templates/author_inspire.py [--only 1_large_diameter] [--dry-run]
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from author_allegro import Result, Shaping, VirtualObject, run, shape

ACTUATED = [
    "thumb_proximal_yaw_joint",
    "thumb_proximal_pitch_joint",
    "index_proximal_joint",
    "middle_proximal_joint",
    "ring_proximal_joint",
    "pinky_proximal_joint",
]


def couplings(hand) -> list[tuple[str, str, np.ndarray]]:  # type: ignore[no-untyped-def]
    """The joint equality constraints of the model: (coupled joint, driving joint, polycoef (5,))."""
    from dexonomy_core.hand.coupling import joint_couplings

    return [
        (c.follower, c.driver, np.array(c.polycoef)) for c in joint_couplings(hand) if c.kind == "equality"
    ]


def coupled_joints(hand, actuated: dict[str, float]) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Every joint from the actuated ones: q1 = Σ c_i q2^i for each equality constraint."""
    from dexonomy_core.hand.coupling import coupled

    return coupled(hand, actuated)


def actuated_shaping(hand, start: dict[str, float]) -> Shaping:  # type: ignore[no-untyped-def]
    """Shape on the actuated joints; the bounds keep every coupled joint within its range too."""
    m = hand.model
    lo = np.array([m.jnt_range[m.joint(j).id][0] for j in ACTUATED])
    hi = np.array([m.jnt_range[m.joint(j).id][1] for j in ACTUATED])
    for j1, j2, c in couplings(hand):  # linear couplings with c1 > 0: map the coupled range back
        assert np.allclose(c[2:], 0) and c[1] > 0, "only increasing linear couplings are handled"
        r1 = m.jnt_range[m.joint(j1).id]
        k = ACTUATED.index(j2)
        lo[k] = max(lo[k], (r1[0] - c[0]) / c[1])
        hi[k] = min(hi[k], (r1[1] - c[0]) / c[1])
    lo, hi = lo + 1e-6, hi - 1e-6

    def expand(x: np.ndarray) -> dict[str, float]:
        return coupled_joints(hand, {j: float(v) for j, v in zip(ACTUATED, x, strict=True)})

    x0 = np.clip(np.array([start[j] for j in ACTUATED]), lo + 1e-4, hi - 1e-4)
    return Shaping(expand, lo, hi, x0)


def equality_violation(hand, joints: dict[str, float]) -> float:  # type: ignore[no-untyped-def]
    """Largest |q1 − Σ c_i q2^i| over the model's joint equality constraints, radians."""
    return max(
        abs(joints[j1] - sum(c[i] * joints[j2] ** i for i in range(5))) for j1, j2, c in couplings(hand)
    )


def _inspire():  # type: ignore[no-untyped-def]
    from dexonomy_core.hand import load_hand

    return load_hand("inspire")


def _a(**over: float) -> dict[str, float]:
    """An actuated start pose: fingers half curled, thumb swung across the palm; override by
    ``yaw``, ``pitch`` or a finger name (its curl)."""
    a = {
        "thumb_proximal_yaw_joint": 1.1,
        "thumb_proximal_pitch_joint": 0.3,
        "index_proximal_joint": 0.6,
        "middle_proximal_joint": 0.6,
        "ring_proximal_joint": 0.6,
        "pinky_proximal_joint": 0.6,
    }
    names = {"yaw": "thumb_proximal_yaw_joint", "pitch": "thumb_proximal_pitch_joint"}
    a.update({names.get(k, f"{k}_proximal_joint"): v for k, v in over.items()})
    return a


FINGERS = ["index", "middle", "ring", "pinky"]


def _pads(fingers: Sequence[str], links: Sequence[str]) -> list[str]:
    return [f"{f}_{link}_pad" for f in fingers for link in links]


def _make(
    slug: str,
    obj: VirtualObject,
    touch: Sequence[str],
    notes: str,
    *,
    start: dict[str, float] | None = None,
    move: Sequence[Sequence[float]] = ((1, 0, 0), (0, 1, 0)),
    clear: Sequence[str] = (),
    sides: Sequence[str] = (),
    posture_weight: float = 0.1,
    name: str | None = None,
) -> Callable[[], Result]:
    """``name``: the template's file name when it is a variant (default: the slug)."""

    def make() -> Result:
        hand = _inspire()
        r = shape(
            hand,
            slug,
            name or slug,
            obj,
            touch,
            actuated_shaping(hand, start or _a()),
            clear=clear,
            sides=sides,
            move=move,
            posture_weight=posture_weight,
            notes=notes + "; shaped on the 6 actuated joints, coupled joints from the mimic equalities",
        )
        v = equality_violation(hand, r.template.joints)  # type: ignore[attr-defined]
        if v > 1e-6:
            r.failed.append(f"equality constraints violated by {v:.2g} rad")
        return r

    return make


PALM_X = -0.0228
"""x of the Inspire palm surface (root frame: the palm faces -x, fingers point -y, index at -z,
little finger at +z, thumb below the index at -z)."""


def _cyl(r: float, y: float, x: float | None = None, z: float = 0.0) -> VirtualObject:
    """A cylinder across the palm (axis along z, touching the palm unless ``x`` is given)."""
    return VirtualObject("cylinder", (PALM_X - r if x is None else x, y, z), (0, 0, 1), r, r)


def _sph(r: float, y: float, x: float | None = None, z: float = 0.0) -> VirtualObject:
    return VirtualObject("sphere", (PALM_X - r if x is None else x, y, z), (1, 0, 0), r, r)


WRAP = _pads(FINGERS, ["proximal", "intermediate"])
TIPS = _pads(FINGERS, ["intermediate"])

TEMPLATES: dict[str, Callable[[], Result]] = {
    "1_large_diameter": _make(
        "1_large_diameter",
        _cyl(0.035, y=-0.12),
        [*WRAP, "thumb_distal_pad", "thumb_intermediate_pad", "palm_distal"],
        "palm, both links of the four fingers and the thumb round a virtual cylinder of radius 3.5 cm",
    ),
    # The thumb closes over the fingers (abducted thumb, as in the taxonomy's picture): with the
    # thumb swung aside the object is held by the fingers alone and turns under the ±x pulls of
    # validation (0 of 30 validated on YCB at 0.05 / 0.08; with the thumb 9 of 22).
    "2_small_diameter": _make(
        "2_small_diameter",
        _cyl(0.015, y=-0.12),
        [*WRAP, "thumb_distal_pad", "palm_distal"],
        "palm, both links of the four fingers and the thumb tip round a virtual cylinder of radius 1.5 cm",
    ),
    "2_small_diameter_r2": _make(
        "2_small_diameter",
        _cyl(0.02, y=-0.12),
        [*WRAP, "thumb_distal_pad", "palm_distal"],
        "palm, both links of the four fingers and the thumb tip round a virtual cylinder of radius 2 cm",
        name="2_small_diameter_r2",
    ),
    "3_medium_wrap": _make(
        "3_medium_wrap",
        _cyl(0.025, y=-0.12),
        [*WRAP, "thumb_distal_pad", "palm_distal"],
        "palm, both links of the four fingers and the thumb tip round a virtual cylinder of radius 2.5 cm",
    ),
    "6_prismatic_4_finger": _make(
        "6_prismatic_4_finger",
        _cyl(0.02, y=-0.17, x=-0.06),
        [*TIPS, "thumb_distal_pad"],
        "the four finger pads opposed by the thumb pad across a virtual bar of radius 2 cm",
        clear=["palm_distal", "palm_centre"],
    ),
    "7_prismatic_3_finger": _make(
        "7_prismatic_3_finger",
        _cyl(0.02, y=-0.17, x=-0.06, z=-0.01),
        [*TIPS[:3], "thumb_distal_pad"],
        "index, middle and ring pads opposed by the thumb pad across a virtual bar of radius 2 cm; little curled",
        start=_a(pinky=1.4),
        clear=["palm_distal", "palm_centre"],
    ),
    "8_prismatic_2_finger": _make(
        "8_prismatic_2_finger",
        _cyl(0.015, y=-0.17, x=-0.06, z=-0.02),
        [*TIPS[:2], "thumb_distal_pad"],
        "index and middle pads opposed by the thumb pad across a virtual bar of radius 1.5 cm; ring and little curled",
        start=_a(ring=1.4, pinky=1.4),
        clear=["palm_distal", "palm_centre"],
    ),
    # Both links of every finger, as the taxonomy has it for #11 (I/M/R/L d m, T d m): the index
    # and little proximal links reach a sphere only from a radius of 5 cm (the fingers cannot
    # spread). Against the distal-links-only template of radius 4 cm on YCB at 0.05 / 0.08 / 0.11
    # x 4 attempts x 2 epochs: 64 validated of 124 candidates (was 64 of 128), OSR 52 % (46 %),
    # CLN 7.2 (6.0).
    "11_power_sphere": _make(
        "11_power_sphere",
        _sph(0.05, y=-0.12, x=PALM_X - 0.053),
        [*WRAP, "thumb_distal_pad", "thumb_intermediate_pad"],
        "both links of the four fingers and the thumb round a virtual sphere of radius 5 cm close to the palm",
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ),
    "13_precision_sphere": _make(
        "13_precision_sphere",
        _sph(0.035, y=-0.17, x=-0.07),
        [*TIPS, "thumb_distal_pad"],
        "the four finger pads and the thumb pad on a virtual sphere of radius 3.5 cm",
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
        clear=["palm_distal", "palm_centre"],
    ),
    "14_tripod": _make(
        "14_tripod",
        _sph(0.02, y=-0.17, x=-0.06, z=-0.02),
        [*TIPS[:2], "thumb_distal_pad"],
        "index, middle and thumb pads on a virtual sphere of radius 2 cm; ring and little curled",
        start=_a(ring=1.4, pinky=1.4),
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
        clear=["palm_distal", "palm_centre"],
    ),
    "27_quadpod": _make(
        "27_quadpod",
        _sph(0.025, y=-0.17, x=-0.06, z=-0.01),
        [*TIPS[:3], "thumb_distal_pad"],
        "index, middle, ring and thumb pads on a virtual sphere of radius 2.5 cm; little curled",
        start=_a(pinky=1.4),
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
        clear=["palm_distal", "palm_centre"],
    ),
    # Every link the taxonomy lists for #26 (palm, I/M/R/L d m p, T d m): like #11, the index
    # and little proximal links need a 5 cm sphere. Against the 4 cm template without those two
    # links on YCB at 0.05 / 0.08 / 0.11 x 4 attempts x 2 epochs: 63 validated of 98 candidates
    # (was 29 of 49), OSR 48 % (20 %), CLN 7.4 (7.2).
    "26_sphere_4_finger": _make(
        "26_sphere_4_finger",
        _sph(0.05, y=-0.12),
        [*WRAP, "thumb_distal_pad", "thumb_intermediate_pad", "palm_distal"],
        "palm, both links of the four fingers and the thumb round a virtual sphere of radius 5 cm",
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ),
    "28_sphere_3_finger": _make(
        "28_sphere_3_finger",
        _sph(0.035, y=-0.12, z=-0.01),
        [
            *_pads(FINGERS[:3], ["proximal", "intermediate"]),
            "thumb_distal_pad",
            "thumb_intermediate_pad",
            "palm_distal",
        ],
        "palm, both links of index, middle and ring and the thumb round a virtual sphere of radius 3.5 cm; little curled",
        start=_a(pinky=1.4),
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ),
    "9_palmar_pinch": _make(
        "9_palmar_pinch",
        _sph(0.012, y=-0.17, x=-0.05, z=-0.03),
        ["index_intermediate_pad", "thumb_distal_pad"],
        "index and thumb pads pinching a virtual sphere of radius 1.2 cm; other fingers curled",
        start=_a(middle=1.4, ring=1.4, pinky=1.4),
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ),
    "33_inferior_pincer": _make(
        "33_inferior_pincer",
        _sph(0.018, y=-0.16, x=-0.05, z=-0.03),
        ["index_intermediate_pad", "index_proximal_pad", "thumb_distal_pad", "thumb_intermediate_pad"],
        "both links of the index against the thumb's distal links round a virtual sphere of radius 1.8 cm; others curled",
        start=_a(middle=1.4, ring=1.4, pinky=1.4),
        move=((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ),
    "31_ring": _make(
        "31_ring",
        _cyl(0.02, y=-0.12, z=-0.02),
        [
            "index_intermediate_pad",
            "index_proximal_pad",
            "middle_proximal_pad",
            "thumb_distal_pad",
            "thumb_intermediate_pad",
            "palm_distal",
        ],
        "index wrapped round a virtual cylinder of radius 2 cm against the thumb, middle proximal and palm support",
        move=((1, 0, 0), (0, 1, 0)),
    ),
}


if __name__ == "__main__":
    run(TEMPLATES, "tools/templates/author_inspire.py")
