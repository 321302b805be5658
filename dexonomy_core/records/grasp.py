"""Records of refinement, validation and the full record of one grasp attempt.

Frames: ``T_world_obj`` is the object pose in the world; a :class:`HandPose`'s ``root_pose`` is
the world pose of the hand's root body frame (the palm), the convention of the DexGraspBench
export (docs/protocol.md). Joint vectors follow the record's ``joint_names`` (MuJoCo joint order).
"""

# ruff: noqa: RUF009  (array()/record() are dataclass field factories, like dataclasses.field)

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from dexonomy_core.records.alignment import AlignmentCandidate
from dexonomy_core.records.attempt import Attempt
from dexonomy_core.records.base import Record, RecordError, array, record, records

DIRECTIONS = ("+x", "-x", "+y", "-y", "+z", "-z")
"""The six external-force directions of validation, in the order of every (6,) array: the axes of
the validation's world, which for our own grasps is the object's frame (the validate stage poses
each grasp there, as the reference does)."""


@dataclass(frozen=True, eq=False)
class HandPose(Record):
    """A hand configuration: root pose in the world and joint angles.

    Attributes:
        root_pose: (7,) float64, world pose of the hand root body (m, quat w,x,y,z).
        qpos: (n,) float64, joint angles (radians; metres for prismatic joints) in the
            owning record's ``joint_names`` order.
    """

    root_pose: np.ndarray = array(np.float64, (7,), doc="world pose of the hand root body, m + quat wxyz")
    qpos: np.ndarray = array(np.float64, (-1,), doc="joint angles, radians, record's joint_names order")

    def as_qpos(self) -> np.ndarray:
        """(7 + n,) float64: root pose followed by the joints (DexGraspBench ``*_qpos``)."""
        return np.concatenate([self.root_pose, self.qpos])

    @classmethod
    def from_qpos(cls, qpos: np.ndarray) -> HandPose:
        """Split a (7 + n,) vector (root pose then joints)."""
        q = np.asarray(qpos, dtype=np.float64)
        return cls(root_pose=q[:7], qpos=q[7:])


@dataclass(frozen=True, eq=False)
class MeasuredContact(Record):
    """A hand contact of a refined or validated grasp, with the object point it meets.

    Attributes:
        link: hand link (MuJoCo body name).
        point_link: (3,) float64, metres, link frame: the hand point.
        normal_link: (3,) float64, unit, link frame, pointing out of the hand.
        point_obj: (3,) float64, metres, object frame: nearest object point (at the record's scale).
        distance: signed distance hand point -> object surface, metres (negative = penetration).
        normal_force: QP normal force at this contact (λ = 1 units; NaN if not solved).
    """

    link: str
    point_link: np.ndarray = array(np.float64, (3,), doc="metres, link frame")
    normal_link: np.ndarray = array(np.float64, (3,), doc="unit, link frame, out of the hand")
    point_obj: np.ndarray = array(np.float64, (3,), doc="metres, object frame")
    distance: float = float("nan")
    normal_force: float = float("nan")


@dataclass(frozen=True, eq=False)
class StageVerdict(Record):
    """What one stage said about one attempt.

    Attributes:
        stage: stage kind (``"align"``, ``"refine"``, ``"validate"``, ``"evolve"``).
        name: the implementation's registered name (``"mujoco"``).
        passed: whether the attempt went on past this stage.
        reason: why it was dropped (``""`` when it passed), human-readable.
        filter: the stage's filter that dropped it (``""`` when it passed).
    """

    stage: str
    name: str
    passed: bool
    reason: str = ""
    filter: str = ""


@dataclass(frozen=True, eq=False)
class RefinedGrasp(Attempt):
    """Output of the refinement stage for one candidate (its :class:`Attempt` fields: the
    candidate's).

    Attributes:
        T_world_obj: (7,) float64, object pose in the world (m, quat w,x,y,z).
        joint_names: hand joint names, the order of every ``qpos``.
        pregrasp: hand pushed back by the pre-grasp margin.
        grasp: the refined grasp pose.
        squeeze: the squeeze pose (targets that press the contacts, METHOD.md §4).
        contacts: measured contacts at ``grasp``.
        quality: grasp-quality QP residual at ``grasp`` (lower is better; NaN if not solved).
        checks: filter name -> passed, in the order the filters ran.
        reason: why it failed (``""`` if every check passed).
        steps: simulation steps the refinement took.
    """

    T_world_obj: np.ndarray = array(np.float64, (7,), doc="object pose in the world")
    joint_names: tuple[str, ...] = ()
    pregrasp: HandPose | None = record(HandPose, optional=True)
    grasp: HandPose | None = record(HandPose, optional=True)
    squeeze: HandPose | None = record(HandPose, optional=True)
    contacts: tuple[MeasuredContact, ...] = records(MeasuredContact)
    quality: float = float("nan")
    checks: dict[str, bool] | None = None
    reason: str = ""
    steps: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "checks", {str(k): bool(v) for k, v in (self.checks or {}).items()})
        n = len(self.joint_names)
        for label in ("pregrasp", "grasp", "squeeze"):
            pose = getattr(self, label)
            if pose is not None and len(pose.qpos) != n:
                raise RecordError(
                    f"RefinedGrasp.{label} has {len(pose.qpos)} joints but joint_names has {n}",
                    "give one angle per joint name",
                )

    @property
    def passed(self) -> bool:
        """Every check passed and the three poses exist."""
        assert self.checks is not None
        return (
            not self.reason
            and all(self.checks.values())
            and None not in (self.pregrasp, self.grasp, self.squeeze)
        )


@dataclass(frozen=True, eq=False)
class ValidationResult(Record):
    """Outcome of the simulation test of one grasp (docs/protocol.md).

    Attributes:
        id: the grasp's id.
        success: the object stayed within the limits in every direction.
        displacement: (6,) float64, metres: object displacement under each force in
            :data:`DIRECTIONS` order, along the object's axes (NaN for directions not simulated
            after an early stop).
        rotation: (6,) float64, radians: object rotation angle under each force (NaN as above).
        reason: why it failed (``""`` on success), e.g. ``"moved 7.2 cm under +z (limit 5 cm)"``.
        friction: friction setting name (``"normal"`` 0.6/0.02, ``"hard"`` 0.3/0.002).
        penetration: largest hand-object penetration over the trajectory, metres (>= 0).
        sim_steps: simulation steps run.
        seconds: wall time of this validation, s.
    """

    id: str
    success: bool
    displacement: np.ndarray = array(
        np.float64, (6,), default=np.full(6, np.nan), doc="metres, per direction"
    )
    rotation: np.ndarray = array(np.float64, (6,), default=np.full(6, np.nan), doc="radians, per direction")
    reason: str = ""
    friction: str = "normal"
    penetration: float = float("nan")
    sim_steps: int = 0
    seconds: float = float("nan")

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.success and self.reason:
            raise RecordError(f"validation of {self.id!r} succeeded but has a reason", "leave reason empty")
        if not self.success and not self.reason:
            raise RecordError(f"validation of {self.id!r} failed without a reason", "say why it failed")


@dataclass(frozen=True, eq=False)
class Grasp(Attempt):
    """The full record of one grasp attempt, whatever stage it reached (its :class:`Attempt`
    fields: the alignment candidate's).

    Attributes:
        T_world_obj: (7,) float64, object pose in the world (m, quat w,x,y,z).
        n_evo: the template's evolution depth.
        joint_names: hand joint names, the order of every ``qpos``.
        pregrasp: pre-grasp pose (``None`` if refinement never produced one).
        grasp: grasp pose.
        squeeze: squeeze pose.
        contacts: measured contacts at the grasp pose.
        metrics: metric name -> value (docs/protocol.md: ``cln``, ``cdc_mm``, ``pd_mm``, ``spd_mm``...).
        verdicts: every stage's verdict, in pipeline order.
        validation: the validation outcome (``None`` if the attempt never reached it).
    """

    T_world_obj: np.ndarray = array(np.float64, (7,), doc="object pose in the world")
    n_evo: int = 0
    joint_names: tuple[str, ...] = ()
    pregrasp: HandPose | None = record(HandPose, optional=True)
    grasp: HandPose | None = record(HandPose, optional=True)
    squeeze: HandPose | None = record(HandPose, optional=True)
    contacts: tuple[MeasuredContact, ...] = records(MeasuredContact)
    metrics: dict[str, float] | None = None
    verdicts: tuple[StageVerdict, ...] = records(StageVerdict)
    validation: ValidationResult | None = record(ValidationResult, optional=True)

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "metrics", {str(k): float(v) for k, v in (self.metrics or {}).items()})

    @property
    def success(self) -> bool:
        """Validated successfully and no stage dropped it."""
        return (
            self.validation is not None and self.validation.success and all(v.passed for v in self.verdicts)
        )

    @property
    def failed_stage(self) -> StageVerdict | None:
        """The first verdict that did not pass (``None`` if none failed)."""
        return next((v for v in self.verdicts if not v.passed), None)

    @classmethod
    def from_stages(
        cls,
        candidate: AlignmentCandidate,
        *,
        T_world_hand: np.ndarray | None = None,
        n_evo: int = 0,
        refined: RefinedGrasp | None = None,
        validation: ValidationResult | None = None,
        verdicts: Sequence[StageVerdict] = (),
        metrics: dict[str, float] | None = None,
    ) -> Grasp:
        """Assemble the record of one attempt from what each stage produced.

        Args:
            candidate: the alignment candidate (gives id, object, scale, template).
            T_world_hand: (7,) root pose of the hand in the world at alignment, used for the
                object pose when there is no refined grasp (default: identity).
            n_evo: the template's evolution depth.
            refined: the refinement output, if the attempt got that far.
            validation: the validation outcome, if the attempt got that far.
            verdicts: every stage's verdict, in pipeline order.
            metrics: metric values.
        """
        ids = {candidate.id} | {r.id for r in (refined, validation) if r is not None}
        if len(ids) != 1:
            raise RecordError(
                f"records of different attempts were combined: {sorted(ids)}", "combine one attempt's records"
            )
        extra: dict[str, Any] = {}
        if refined is not None:
            extra = {
                "T_world_obj": refined.T_world_obj,
                "joint_names": refined.joint_names,
                "pregrasp": refined.pregrasp,
                "grasp": refined.grasp,
                "squeeze": refined.squeeze,
                "contacts": refined.contacts,
            }
        else:
            from dexonomy_core.so3 import IDENTITY_POSE

            extra = {
                "T_world_obj": candidate.T_world_obj(IDENTITY_POSE if T_world_hand is None else T_world_hand)
            }
        return cls(
            **candidate.attempt(),
            n_evo=n_evo,
            metrics=metrics,
            verdicts=tuple(verdicts),
            validation=validation,
            **extra,
        )
