"""Configuration of the MuJoCo validator (the stage config and the engine's settings in one)."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, field_validator, model_validator

from dexonomy_core.sim.scene import FRICTION_PRESETS, RootWeld, friction_preset
from dexonomy_core.stages.base import StageConfig

PROTOCOLS: dict[str, dict[str, object]] = {
    "dexonomy": {},
    "dexgraspbench": {
        "object_mass": 0.1,
        "force_per_kg": 10.0,
        "duration_s": 2.0,
        "max_displacement_m": 0.05,
        "max_rotation_deg": 15.0,
        "max_penetration_m": 0.01,
        "max_self_penetration_m": 0.01,
        "penetration_poses": ("pregrasp",),
        "segment_steps": 100,
        "waypoints": 10,
        "settle_steps": 0,
        "check_every": 50,
        "root": "weld",
        "root_frame": "dexgraspbench",
        "hand_variant": "dexgraspbench",
        "hand_self_collision": True,
        "object_priority": False,
        "hand_solref": (0.005, 1.0),
        "hand_solimp": (0.5, 0.99, 0.0001),
        "early_exit": False,
    },
}
"""Named protocols: the settings each one fixes (they win over any given value).
``dexgraspbench`` reproduces DexGraspBench's ``task=eval`` (commit 1e7a5a6, docs/protocol.md)."""


class MujocoValidateConfig(StageConfig):
    """Settings of the validation protocol (docs/protocol.md) and of its speed-ups.

    Protocol (the defaults are the reported numbers' protocol: the paper's checks on
    DexGraspBench's physics of hand and contacts; ``docs/decisions/0001-validation-physics.md``):

    Attributes:
        preset: the named protocol: ``"dexonomy"`` (the defaults below) or
            ``"dexgraspbench"``, which fixes the settings of :data:`PROTOCOLS` to reproduce
            DexGraspBench's verdicts (``dexonomy validate --protocol dexgraspbench``).
        friction: ``"normal"`` (0.6 / 0.02), ``"hard"`` (0.3 / 0.002) or a
            ``[tangential, torsional]`` pair.
        object_mass: kg; the object's inertia comes from its convex pieces.
        force_per_kg: N per kg of object mass for the external force (10: 1 N at 0.1 kg).
        duration_s: seconds the force is applied in each of the six directions.
        max_displacement_m: the object fails if its origin moves this far (metres) from its
            initial pose at any time while a force acts.
        max_rotation_deg: the object fails if it rotates this much (degrees) from its
            initial orientation at any time while a force acts.
        max_penetration_m: the grasp fails before simulation if the hand penetrates the
            object deeper than this (metres) at one of ``penetration_poses``.
        penetration_poses: the poses checked for penetration. The squeeze pose is a control
            target beyond contact (the fingers stop on the object), so by default only the
            pre-grasp and grasp poses are checked, as DexGraspBench checks its start pose;
            add ``"squeeze"`` for the stricter reading. All three depths are recorded.
        segment_steps: simulation steps of each trajectory segment (pre-grasp → grasp and
            grasp → squeeze), 0.4 s at 100.
        settle_steps: steps holding the squeeze targets before the force is applied.
        waypoints: 0: the root and the actuator targets move every step of a segment; k > 0:
            they jump through k evenly spaced waypoints, each held ``segment_steps / k`` steps.
        check_every: steps between two checks of the object pose while a force acts (1: every
            step; a check that exceeds a limit fails the grasp).
        max_self_penetration_m: also fail a grasp whose hand penetrates itself deeper than
            this at one of ``penetration_poses`` (None: not checked; needs
            ``hand_self_collision``).
        root: ``"mocap"``: the hand root follows its trajectory exactly (kinematic);
            ``"weld"``: a free root held by a soft weld (``root_weld_solref/solimp``) to it.
        root_frame: the weld holds the origin of this root frame of the hand
            (``hand.root_frame(name)``; None: the root body's origin).
        root_weld_solref, root_weld_solimp: the weld's solver parameters.
        hand_variant: load the hand's variant of this name (``load_hand(..., variant=)``).
        hand_self_collision: hand links also collide with each other.
        object_priority: hand–object contacts take the object's contact parameters (else
            both geoms get the friction and MuJoCo mixes their solref / solimp).
        hand_solref, hand_solimp: set on every hand geom (None keeps the model's).

    Speed-ups (none changes a verdict of the full protocol; ``tools/bench/validate.py`` checks it):

    Attributes:
        stop_on_failure: stop at the first failed direction (the others stay NaN).
        early_exit: stop a direction early once the object is at rest and the displacement
            and rotation projected over the remaining time stay within ``rest_safety`` of
            the limits.
        rest_min_s: seconds of force before the early exit is considered.
        rest_window_s: seconds the object must stay at rest before the early exit.
        rest_linear_speed: m/s below which the object counts as at rest.
        rest_angular_speed: rad/s below which the object counts as at rest.
        rest_safety: fraction of the limits the projected motion must stay within.
        objects_dir: folder of prepared objects (``<objects_dir>/<object_id>/``) for the
            stage, which reads each RefinedGrasp's object from there.
        force_frame: the frame whose axes the six forces follow in the stage: ``"object"``
            (default; the object at the origin in its own orientation, the hand posed around
            it, as the reference validates) or ``"world"`` (the record's world, e.g. the world
            of a DexGraspBench file with a non-identity ``obj_pose``).
        jobs: worker processes for batches (1: in this process).
    """

    friction: str | tuple[float, float] = "normal"
    object_mass: float = Field(0.1, gt=0)
    force_per_kg: float = Field(10.0, ge=0)
    duration_s: float = Field(2.0, gt=0)
    max_displacement_m: float = Field(0.05, gt=0)
    max_rotation_deg: float = Field(15.0, gt=0)
    max_penetration_m: float = Field(0.01, ge=0)
    penetration_poses: tuple[Literal["pregrasp", "grasp", "squeeze"], ...] = ("pregrasp", "grasp")
    segment_steps: int = Field(100, ge=1)
    settle_steps: int = Field(0, ge=0)
    preset: Literal["dexonomy", "dexgraspbench"] = "dexonomy"
    waypoints: int = Field(10, ge=0)
    check_every: int = Field(1, ge=1)
    max_self_penetration_m: float | None = Field(0.01, ge=0)
    root: Literal["mocap", "weld"] = "weld"
    root_frame: str | None = "dexgraspbench"
    root_weld_solref: tuple[float, float] = RootWeld().solref
    root_weld_solimp: tuple[float, float, float, float, float] = RootWeld().solimp
    hand_variant: str | None = "dexgraspbench"
    hand_self_collision: bool = True
    object_priority: bool = False
    hand_solref: tuple[float, float] | None = (0.005, 1.0)
    hand_solimp: tuple[float, float, float] | None = (0.5, 0.99, 0.0001)

    stop_on_failure: bool = True
    early_exit: bool = True
    rest_min_s: float = Field(0.2, ge=0)
    rest_window_s: float = Field(0.1, ge=0)
    rest_linear_speed: float = Field(1e-3, ge=0)
    rest_angular_speed: float = Field(1e-2, ge=0)
    rest_safety: float = Field(0.5, gt=0, le=1)

    objects_dir: str | None = None
    force_frame: Literal["object", "world"] = "object"
    jobs: int = Field(1, ge=1)

    @model_validator(mode="before")
    @classmethod
    def _apply_protocol(cls, values: object) -> object:
        if isinstance(values, dict) and values.get("preset") is not None:
            name = str(values["preset"])
            if name in PROTOCOLS:
                return {**values, **PROTOCOLS[name]}
        return values

    @model_validator(mode="after")
    def _segments_split(self) -> MujocoValidateConfig:
        if self.waypoints and self.segment_steps % self.waypoints:
            raise ValueError(
                f"segment_steps {self.segment_steps} is not a multiple of waypoints {self.waypoints}"
            )
        return self

    @field_validator("friction")
    @classmethod
    def _known_friction(cls, value: str | tuple[float, float]) -> str | tuple[float, float]:
        friction_preset(value)  # raises ConfigError on a bad value
        return value

    @property
    def friction_pair(self) -> tuple[float, float]:
        """(tangential, torsional) coefficients."""
        return friction_preset(self.friction)

    @property
    def friction_name(self) -> str:
        """The preset name, or ``"mu=<t>/<r>"`` for an explicit pair."""
        if isinstance(self.friction, str):
            return self.friction.strip().lower()
        pair = self.friction_pair
        for name, preset in FRICTION_PRESETS.items():
            if preset == pair:
                return name
        return f"mu={pair[0]:g}/{pair[1]:g}"

    @property
    def max_rotation_rad(self) -> float:
        return math.radians(self.max_rotation_deg)

    def protocol(self) -> dict[str, object]:
        """The settings that decide verdicts (for run configs and benchmark printouts)."""
        keep = (
            "friction",
            "object_mass",
            "force_per_kg",
            "duration_s",
            "max_displacement_m",
            "max_rotation_deg",
            "max_penetration_m",
            "penetration_poses",
            "segment_steps",
            "settle_steps",
            "preset",
            "waypoints",
            "check_every",
            "max_self_penetration_m",
            "root",
            "hand_variant",
            "hand_self_collision",
            "object_priority",
        )
        out: dict[str, object] = {k: getattr(self, k) for k in keep}
        out["friction_pair"] = list(self.friction_pair)
        return out
