"""Configuration of the MuJoCo refinement stage (METHOD.md §4, paper §IV-C)."""

from __future__ import annotations

from pydantic import Field, field_validator

from dexonomy_core.sim.scene import friction_preset
from dexonomy_core.stages.base import StageConfig


class MujocoRefineConfig(StageConfig):
    """Settings of the simulation-based local refinement.

    Refinement (object fixed, hand refined):

    Attributes:
        k_normal: N/m, virtual spring along the object normal at each contact's target point,
            pulling the hand point (fixed in its link) toward the object point (fixed in the
            world). The position actuators hold each outer step's start joints, so a link closes
            a fraction of its remaining gap per outer step, growing with the springs: at 500 /
            100 N/m many links stopped 2-3 mm short of the object (the early stop sees them
            converging) and failed the 2 mm contact check. Re-refining the same candidates (YCB, 0.05/0.08, 2 attempts; Shadow 33 types /
            Inspire 15 / Allegro 12) passed 148 / 58 / 25 at 500 / 100 N/m against 201 / 71 / 32 at
            3000 / 600; end to end, with ``relax_outer_steps`` and ``max_penetration_m`` below:
            Allegro fingertip (18 YCB x 0.05/0.11/0.17 x 8 attempts x 2 epochs) 214 -> 227
            validated, OSR 70 -> 81 %, PD and SPD 0.
        k_tangent: N/m, the same spring's stiffness across the normal (a fifth of ``k_normal`` in
            the measurements above).
        palm_contact_gain: factor on both springs of contacts on the hand's palm links. The palm
            moves only with the root, which is heavy and held by the weld, while the finger
            springs pull the other way: at 1 a Shadow 2_small_diameter palm stayed 7-13 mm
            off the object in 11 of 12 attempts on YCB banana / marker; at 20 (with the
            alignment's ``palm_contact_weight`` 20) 11 of 12 passed the refinement.
        outer_steps: at most this many quasi-static outer steps (velocities zeroed, actuator
            targets reset to the current joints, virtual forces recomputed).
        substeps: MuJoCo steps per outer step (virtual forces recomputed every step).
        timestep: seconds per MuJoCo step.
        contact_margin_m: hand–object contact margin while refining: MuJoCo pushes a hand geom
            away once it is closer than this (gap 0, so the margin is active).
        contact_solref: ``[timeconst s, dampratio]`` of hand–object contacts while refining
            (stiffer than MuJoCo's default 0.02 so the 1 mm margin holds under the virtual
            forces; keep timeconst >= 2 × timestep).
        contact_solimp: ``[dmin, dmax, width m]`` impedance of the same contacts.
        joint_limit_solref: ``[timeconst s, dampratio]`` of the joint limits while refining
            (stiffer than MuJoCo's default 0.02 so the virtual springs cannot drag a joint
            past its range; None keeps the model's).
        recompute_targets: recompute each contact's nearest object point every outer step
            (False: fixed in the world from the start, as in the paper, so the hand cannot drift).
        early_stop_m: stop once no contact got closer to its target by more than this during an
            outer step and nothing penetrates.
        relax_outer_steps: at most this many outer steps with the springs off after the loop,
            while a link is inside the object or inside another link: the stiff springs can press
            a link through the margin or into a neighbouring finger, and the contacts then push
            it back out (without them, 3 of 217 validated Allegro fingertip grasps above had PD
            0.002-0.1 mm, and 15 of 92 Allegro per-type refinements failed on hand-hand
            penetration of 0.03-0.5 mm, mostly ``mf_tip``-``rf_distal``; with them 1 did).
        root_weld_solref: ``[timeconst s, dampratio]`` of the soft weld that holds the hand's
            free root to a mocap body at its start pose (the root yields a little to the forces).
            At MuJoCo's default 0.02 s the root moved 0.2-0.3 mm / 1-3° while a finger stopped
            2.1-5 mm short of the object (its joints cannot close the gap alone): re-refining the
            126 contact-filter failures of the Allegro fingertip protocol on the thin YCB objects
            (marker and banana at 0.05, spatula, scissors, screwdriver at 0.05), 39 passed at
            0.05 s (root 0.5-1 mm / 3-5°), 41 at 0.2 s, 0 at 0.02 s. The full protocol (18 YCB x
            6 scales x 20 attempts x 2 epochs, seed 0, normal): GSR 67.8 -> 69.2 %, per request
            62.3 -> 63.8 %, OSR 95.4 -> 99.1 %, PD and SPD 0. Per type (all types, 18 YCB x
            0.05/0.08 x 2 attempts), candidates validated, with palm templates at
            ``palm_root_weld_solref``: Inspire 380 -> 403, Allegro 112 -> 144, Shadow 694 -> 707.
        palm_root_weld_solref: the same weld for a template with a palm contact, whose palm springs
            (``palm_contact_gain``) already move the root: Shadow 1_large_diameter (18 YCB x
            0.05-0.14 x 4 attempts x 2 epochs, the 22 object-scales both runs reached) validated 41
            of 76 at 0.02 s against 24 of 72 at 0.05 s (more rotations under the forces).
        hold_actuators: keep the position actuators on with their targets reset to the current
            joints every outer step (they damp the motion); False disables actuation.
        hand_self_collision: let hand links collide with each other in the simulation.
        self_contact_solref: ``[timeconst s, dampratio]`` of hand–hand contacts while refining
            (None keeps the model's, typically 0.02 s; object geoms have the higher
            priority, so hand–object contacts keep ``contact_solref``). Soft hand–hand contacts let a
            neighbouring finger sink 0.02-0.3 mm into another under the virtual springs, which
            the 0.01 mm self-penetration filter rejects (measured on thin YCB objects, Allegro
            fingertip: 5 of 95 validated at the model's solref, 17 of 106 with 0.004 s and the
            margin below; neutral on the whole set: 127/255 vs 122/243).
        self_contact_margin_m: margin given to every hand geom while refining. MuJoCo adds the
            two geoms' margins of a pair, so hand–hand pairs get twice this (0.2 mm) and
            hand–object pairs ``contact_margin_m`` plus this (1.1 mm with the defaults; the
            measurements above ran so). Hand geom margins of 0.2 mm and more (hand–hand pairs
            0.4 mm and more) turn self-penetration failures into missing-contact ones.

    Filters, in the order they run:

    Attributes:
        max_start_penetration_m: an attempt whose hand starts deeper than this inside the
            object is rejected at once (filter ``penetration``): refinement fixes shallow
            penetration only (the alignment's skeleton filter removes severe ones).
        joint_limit_tol: radians (metres for a prismatic joint) a joint may exceed its range;
            joints within it are clipped into the range, beyond it the attempt is rejected.
        max_penetration_m: deepest hand–object penetration allowed at the grasp pose (0.01 mm:
            the paper's PD is 0).
        max_self_penetration_m: deepest hand–hand penetration allowed at the grasp pose (0: the
            paper's SPD is 0; at 1 mm, 21 of 458 YCB successes had SPD up to 0.9 mm, and at
            0.01 mm with the stiffer springs one of 1128 in the full Allegro fingertip protocol
            had 0.005 mm).
        contact_distance_m: a link touches the object when its signed distance is below this;
            every required-contact group needs one touching link.
        quality_threshold: grasp-quality QP residual (λ = 1 N, caps 1 N per contact, torques
            divided by the object scale) must be below this.
        quality_friction: ``(tangential, torsional)`` friction of the quality QP.

    Outputs:

    Attributes:
        pregrasp_margin_m: the pre-grasp hand keeps at least this clearance from the object
            (paper: 2 cm).
        pregrasp_push_m: extra margin MuJoCo pushes with beyond ``pregrasp_margin_m`` (contacts
            stop pushing at the margin, so this makes the clearance reach it).
        pregrasp_tolerance_m: clearance may fall short of ``pregrasp_margin_m`` by this.
        pregrasp_outer_steps: outer steps of the pre-grasp push at most.
        pregrasp_retreat_m: if the push leaves less clearance than ``pregrasp_margin_m``, the
            root backs straight out by up to this much (0: never) ...
        pregrasp_retreat_tilts_deg: ... along the palm normal first, then along cones of 8
            directions at these angles from it (a long object reaching into the palm only
            clears sideways). Allegro fingertip, 18 YCB x 0.05/0.11/0.17 x 6 attempts x 2
            epochs: pre-grasp failures 19 -> 3, successes 120 -> 128 with (45, 90) against ().
        pregrasp_palm_stays: for a template with a palm contact, the pre-grasp keeps the root at
            the grasp pose (palm geoms collide with nothing meanwhile) and only the fingers open.
            A retreated palm grasp is approached on a straight line while the position-
            controlled fingers lag behind: the fingertips hit the near side of the object first
            and knock the free object away (Shadow 2_small_diameter on YCB banana / marker: 1 of
            11 refined grasps validated; starting at the grasp pose, 6 of 11).
        pregrasp_palm_clearance_m: with the palm staying, every other link must clear the object
            by this much in the pre-grasp (nothing touches at the start). The links next to the
            palm open little: in the Shadow and Allegro normal per-type runs (YCB, H100, at
            2 mm) 16 palm-stays pre-grasps ended 1.0-2.0 mm clear, and 11 of them validate when
            re-validated; of 22 that ended below 1 mm (13 with a link inside), 12 validate.
        pregrasp_palm_fallback: where the fingers of a palm-stays pre-grasp cannot open that
            clear (the proximal phalanges lie over a flat face or a long object), the whole hand
            backs out instead, as for a grasp without a palm contact (push, then retreat), and
            must clear ``pregrasp_margin_m``. Shadow 10_power_disk, 37 refined grasps rejected
            for a palm-stays clearance below 1 mm (proximal links 0.2-8.6 mm inside the object)
            re-given the backed-out pre-grasp: all cleared 20 mm, 29 validate at normal friction
            and 6 at hard (with their rejected pre-grasp: 7 and 2).
        squeeze_gain: the QP contact forces (λ = 1 N total) are multiplied by this before they
            are mapped to joint torques (the reference code uses 10). On MuJoCo 4.1, Allegro
            fingertip grasps on 18 YCB objects x 0.05/0.11/0.17 x 8 attempts x 2 epochs validated
            GSR 0.51 at 15, 0.61 at 22, 0.55 at 30, 0.42 at 40, 0.39 at 60: past ~30 the squeeze
            itself turns the object (the first pull's rotation failures triple). The full protocol
            (6 scales x 20 attempts) gave 950/1688 (0.563) at 22 against 920/1648 (0.558) at 15:
            the reduced set overstated the gain. On MuJoCo 4.0 a six-object subset had given
            0.38 at 10, 0.56 at 15, 0.56 at 20, 0.53 at 30.
        squeeze_steps: MuJoCo steps (contacts off) to let the squeeze targets settle.
        squeeze_close_gaps: the squeeze targets first close each found contact's measured gap
            (the refinement's ≈1 mm margin) through the contact Jacobians, then add the force
            term; off, the force term alone must travel the gap.
        squeeze_close_damping_m: damping of that least-squares solve (metres; larger = smaller
            joint motions where contacts conflict).
        objects_dir: folder of prepared objects (``<objects_dir>/<object_id>/``) used when the
            stage was not given the objects themselves.
        scene_cache: compiled scenes (one per object-scale) kept in memory.
    """

    k_normal: float = Field(3000.0, ge=0)
    k_tangent: float = Field(600.0, ge=0)
    palm_contact_gain: float = Field(20.0, gt=0)
    outer_steps: int = Field(20, ge=1)
    substeps: int = Field(10, ge=1)
    timestep: float = Field(0.002, gt=0)
    contact_margin_m: float = Field(0.001, ge=0)
    contact_solref: tuple[float, float] = (0.004, 1.0)
    contact_solimp: tuple[float, float, float] = (0.95, 0.99, 0.001)
    joint_limit_solref: tuple[float, float] | None = (0.004, 1.0)
    recompute_targets: bool = False
    early_stop_m: float = Field(1e-4, ge=0)
    relax_outer_steps: int = Field(5, ge=0)
    root_weld_solref: tuple[float, float] = (0.05, 1.0)
    palm_root_weld_solref: tuple[float, float] = (0.02, 1.0)
    hold_actuators: bool = True
    hand_self_collision: bool = True
    self_contact_solref: tuple[float, float] | None = (0.004, 1.0)
    self_contact_margin_m: float = Field(1e-4, ge=0)

    max_start_penetration_m: float = Field(0.01, ge=0)
    joint_limit_tol: float = Field(0.03, ge=0)
    max_penetration_m: float = Field(1e-5, ge=0)
    max_self_penetration_m: float = Field(0.0, ge=0)
    contact_distance_m: float = Field(0.002, gt=0)
    quality_threshold: float = Field(1e-3, gt=0)
    quality_friction: tuple[float, float] = (0.6, 0.02)

    pregrasp_margin_m: float = Field(0.02, ge=0)
    pregrasp_push_m: float = Field(0.005, ge=0)
    pregrasp_tolerance_m: float = Field(0.001, ge=0)
    pregrasp_outer_steps: int = Field(60, ge=1)
    pregrasp_retreat_m: float = Field(0.06, ge=0)
    pregrasp_retreat_tilts_deg: tuple[float, ...] = (45.0, 90.0)
    pregrasp_palm_stays: bool = True
    pregrasp_palm_clearance_m: float = Field(0.001, ge=0)
    pregrasp_palm_fallback: bool = True
    squeeze_gain: float = Field(22.0, ge=0)
    squeeze_steps: int = Field(300, ge=1)
    squeeze_close_gaps: bool = True
    squeeze_close_damping_m: float = Field(0.01, gt=0)

    objects_dir: str | None = None
    scene_cache: int = Field(8, ge=1)

    @field_validator("quality_friction")
    @classmethod
    def _friction(cls, value: tuple[float, float]) -> tuple[float, float]:
        return friction_preset(value)
