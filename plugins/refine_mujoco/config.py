"""Configuration of the MuJoCo refinement stage (METHOD.md §4, paper §IV-C)."""

from __future__ import annotations

from pydantic import Field, field_validator

from dexonomy_core.sim.scene import friction_preset
from dexonomy_core.stages.base import StageConfig


class MujocoRefineConfig(StageConfig):
    """Settings of the simulation-based local refinement (why each default has its value:
    docs/decisions/0003-refinement-defaults.md).

    Refinement (object fixed, hand refined):

    Attributes:
        k_normal: N/m, virtual spring along the object normal pulling each contact's hand
            point (fixed in its link) toward its object point (fixed in the world).
        k_tangent: N/m, the same spring's stiffness across the normal.
        palm_contact_gain: factor on both springs of contacts on the hand's palm links.
        outer_steps: at most this many quasi-static outer steps (velocities zeroed, actuator
            targets reset to the current joints, virtual forces recomputed).
        substeps: MuJoCo steps per outer step (virtual forces recomputed every step).
        timestep: seconds per MuJoCo step.
        contact_margin_m: hand–object contact margin while refining (gap 0: the margin pushes).
        contact_solref: ``[timeconst s, dampratio]`` of hand–object contacts while refining
            (keep timeconst >= 2 × timestep).
        contact_solimp: ``[dmin, dmax, width m]`` impedance of the same contacts.
        joint_limit_solref: ``[timeconst s, dampratio]`` of the joint limits while refining
            (None keeps the model's).
        recompute_targets: recompute each contact's nearest object point every outer step
            (False: fixed in the world from the start, as in the paper).
        early_stop_m: stop once no contact got closer to its target by more than this during an
            outer step and nothing penetrates.
        relax_outer_steps: at most this many outer steps with the springs off after the loop,
            while a link is inside the object or inside another link.
        root_weld_solref: ``[timeconst s, dampratio]`` of the soft weld holding the hand's free
            root to a mocap body at its start pose.
        palm_root_weld_solref: the same weld for a template with a palm contact.
        hold_actuators: keep the position actuators on, targets reset to the current joints
            every outer step; False disables actuation.
        hand_self_collision: let hand links collide with each other in the simulation.
        self_contact_solref: ``[timeconst s, dampratio]`` of hand–hand contacts while refining
            (None keeps the model's).
        self_contact_margin_m: margin given to every hand geom while refining (MuJoCo adds the
            two geoms' margins of a pair).

    Filters, in the order they run:

    Attributes:
        max_start_penetration_m: an attempt whose hand starts deeper than this inside the
            object is rejected at once (filter ``penetration``).
        joint_limit_tol: radians (metres for a prismatic joint) a joint may exceed its range;
            within it the joint is clipped, beyond it the attempt is rejected.
        max_penetration_m: deepest hand–object penetration allowed at the grasp pose.
        max_self_penetration_m: deepest hand–hand penetration allowed at the grasp pose.
        contact_distance_m: a link touches the object below this signed distance; every
            required-contact group needs one touching link.
        quality_threshold: grasp-quality QP residual (λ = 1 N, caps 1 N per contact, torques
            divided by the object scale) must be below this.
        quality_friction: ``(tangential, torsional)`` friction of the quality QP.

    Outputs:

    Attributes:
        pregrasp_margin_m: the pre-grasp hand keeps at least this clearance from the object.
        pregrasp_push_m: extra margin MuJoCo pushes with beyond ``pregrasp_margin_m``.
        pregrasp_tolerance_m: clearance may fall short of ``pregrasp_margin_m`` by this.
        pregrasp_outer_steps: outer steps of the pre-grasp push at most.
        pregrasp_retreat_m: if the push leaves too little clearance, the root backs straight
            out by up to this much (0: never) ...
        pregrasp_retreat_tilts_deg: ... along the palm normal first, then along cones of 8
            directions at these angles from it.
        pregrasp_palm_stays: for a template with a palm contact, the pre-grasp keeps the root at
            the grasp pose and only the fingers open.
        pregrasp_palm_clearance_m: with the palm staying, every other link must clear the object
            by this much in the pre-grasp.
        pregrasp_palm_fallback: where a palm-stays pre-grasp cannot open that clear, the whole
            hand backs out instead and must clear ``pregrasp_margin_m``.
        squeeze_gain: factor on the QP contact forces (λ = 1 N total) before they are mapped to
            joint torques (the reference code uses 10).
        squeeze_steps: MuJoCo steps (contacts off) to let the squeeze targets settle.
        squeeze_close_gaps: the squeeze targets first close each found contact's measured gap
            through the contact Jacobians, then add the force term.
        squeeze_close_damping_m: damping of that least-squares solve, metres.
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
