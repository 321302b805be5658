"""Small, real stage implementations of every kind, for testing the contract and the pipeline.

They do simple geometry instead of the paper's method, but honour the whole contract: seeded,
strict configs, ids preserved, every drop with a reason.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence

import numpy as np

from dexonomy_core.records import (
    AlignmentBatch,
    AlignmentCandidate,
    AlignmentRequest,
    Contact,
    ContactGroup,
    Grasp,
    GraspTemplate,
    HandPose,
    MeasuredContact,
    PreparedObject,
    RefinedGrasp,
    StageVerdict,
    ValidationResult,
)
from dexonomy_core.so3 import pose_inverse, quat_normalize
from dexonomy_core.stages import BaseStage, Drop, StageConfig, StageResult

JOINTS = ("j0", "j1", "j2")


def make_template(name: str = "tip_wide", n_evo: int = 0) -> GraspTemplate:
    return GraspTemplate(
        hand="toy",
        grasp_type="fingertip",
        name=name,
        joints={"j0": 0.1, "j1": -0.2, "j2": 0.3},
        contacts=(
            Contact("tip_a", [0.0, 0.0, 0.01], [0.0, 0.0, 1.0]),
            Contact("tip_b", [0.0, 0.01, 0.0], [0, 1.0, 0]),
        ),
        required_groups=(ContactGroup("a", ("tip_a",)), ContactGroup("b", ("tip_b",))),
        n_evo=n_evo,
        parent=None if n_evo == 0 else "tip_wide",
    )


def make_request(samples: int = 200, batch_id: str = "e0") -> AlignmentRequest:
    return AlignmentRequest(
        batch_id=batch_id,
        hand="toy",
        templates=(make_template("tip_wide"), make_template("tip_narrow")),
        objects=(PreparedObject("box", "/objects/box"), PreparedObject("ball", "/objects/ball")),
        scales=(0.05, 0.1),
        samples=samples,
    )


class ToyAligner(BaseStage[AlignmentRequest, AlignmentBatch]):
    """Random object positions in front of the palm; filters by side and by distance."""

    kind = "align"
    name = "toy"

    class Config(StageConfig):
        max_distance: float = 0.15  # metres

    def run(self, batch: AlignmentRequest) -> StageResult[AlignmentBatch]:
        rng = np.random.default_rng(self.config.seed)
        n_pairs = batch.object_scales
        n = batch.samples * n_pairs * max(len(batch.templates), 1)
        n = n if batch.templates and batch.objects else 0
        obj = np.repeat(np.arange(len(batch.objects)), n // max(len(batch.objects), 1))
        scale = np.tile(
            np.repeat(np.array(batch.scales), batch.samples * max(len(batch.templates), 1)),
            len(batch.objects),
        )
        tmpl = rng.integers(0, max(len(batch.templates), 1), size=n)
        pos = rng.normal(0.0, 0.1, size=(n, 3))
        quat = quat_normalize(rng.normal(size=(n, 4)))
        T = np.concatenate([pos, quat], axis=1)
        dist = np.linalg.norm(pos, axis=1)
        rejected = np.full(n, -1, dtype=np.int16)
        rejected[pos[:, 2] < 0.0] = 0
        rejected[(rejected == -1) & (dist > self.config.max_distance)] = 1
        full = AlignmentBatch(
            batch_id=batch.batch_id,
            hand=batch.hand,
            object_ids=tuple(o.id for o in batch.objects),
            template_names=tuple(t.name for t in batch.templates),
            template_types=tuple(t.grasp_type for t in batch.templates),
            filter_names=("pose", "energy"),
            filter_reasons=(
                "object behind the palm",
                f"object centre farther than {self.config.max_distance} m",
            ),
            sample_id=np.arange(n),
            object_index=obj,
            template_index=tmpl,
            scale=scale,
            T_hand_obj=T,
            energy=dist**2,
            rejected_by=rejected,
            values={"distance_m": dist},
        )
        return StageResult.from_alignment(self.kind, self.name, full)


class ToyRefiner(BaseStage[Sequence[AlignmentCandidate], list[RefinedGrasp]]):
    """Keeps candidates closer than ``max_energy``; places the hand so the object is at the origin."""

    kind = "refine"
    name = "toy"

    class Config(StageConfig):
        max_energy: float = 0.005
        pregrasp_margin: float = 0.02

    def run(self, batch: Sequence[AlignmentCandidate]) -> StageResult[list[RefinedGrasp]]:
        kept: list[RefinedGrasp] = []
        drops: list[Drop] = []
        for c in batch:
            T_world_hand = pose_inverse(c.T_hand_obj)  # object at the world origin
            pose = HandPose(T_world_hand, np.array([0.1, -0.2, 0.3]))
            back = T_world_hand.copy()
            back[2] += self.config.pregrasp_margin
            contact = MeasuredContact(
                "tip_a", [0, 0, 0.01], [0, 0, 1.0], [0.0, 0.0, -0.5 * c.object_scale], 0.001, 0.5
            )
            ok = c.energy < self.config.max_energy
            refined = RefinedGrasp(
                **c.attempt(),
                T_world_obj=np.array([0, 0, 0, 1.0, 0, 0, 0]),
                joint_names=JOINTS,
                pregrasp=HandPose(back, pose.qpos),
                grasp=pose,
                squeeze=HandPose(T_world_hand, pose.qpos + 0.05),
                contacts=(contact,),
                quality=float(c.energy),
                checks={"contact": bool(ok)},
                reason="" if ok else f"energy {c.energy:.4f} above {self.config.max_energy}",
            )
            if ok:
                kept.append(refined)
            else:
                drops.append(Drop(c.id, refined.reason, "contact", refined))
        return StageResult.from_items(self.kind, self.name, batch, kept, drops)


def _unit(seed: int, key: str) -> float:
    digest = hashlib.sha256(f"{seed}:{key}".encode()).digest()
    return int.from_bytes(digest[:8], "little") / 2**64


class ToyValidator(BaseStage[Sequence[RefinedGrasp], list[Grasp]]):
    """A seeded pseudo-random displacement per grasp id; success below 5 cm."""

    kind = "validate"
    name = "toy"

    class Config(StageConfig):
        limit_m: float = 0.05

    def run(self, batch: Sequence[RefinedGrasp]) -> StageResult[list[Grasp]]:
        kept: list[Grasp] = []
        drops: list[Drop] = []
        for r in batch:
            disp = np.array([0.06 * _unit(self.config.seed, f"{r.id}{d}") for d in range(6)])
            worst = int(np.argmax(disp))
            ok = bool(disp.max() < self.config.limit_m)
            reason = "" if ok else f"moved {100 * disp[worst]:.1f} cm under direction {worst} (limit 5 cm)"
            val = ValidationResult(r.id, ok, disp, np.zeros(6), reason, sim_steps=3000)
            verdicts = (
                StageVerdict("align", "toy", True),
                StageVerdict("refine", "toy", True),
                StageVerdict(self.kind, self.name, ok, reason, "" if ok else "displacement"),
            )
            cand = AlignmentCandidate(**r.attempt(), T_hand_obj=np.array([0, 0, 0, 1.0, 0, 0, 0]))
            g = Grasp.from_stages(cand, refined=r, validation=val, verdicts=verdicts, metrics={"cln": 2.0})
            if ok:
                kept.append(g)
            else:
                drops.append(Drop(r.id, reason, "displacement", g))
        return StageResult.from_items(self.kind, self.name, batch, kept, drops)


class ToyEvolver(BaseStage[Sequence[Grasp], list[GraspTemplate]]):
    """Each validated grasp becomes a template with n_evo + 1, up to ``max_n_evo``."""

    kind = "evolve"
    name = "toy"

    class Config(StageConfig):
        max_n_evo: int = 2

    def run(self, batch: Sequence[Grasp]) -> StageResult[list[GraspTemplate]]:
        kept: list[GraspTemplate] = []
        drops: list[Drop] = []
        for g in batch:
            if g.n_evo + 1 > self.config.max_n_evo:
                drops.append(
                    Drop(
                        g.id,
                        f"template already evolved {g.n_evo} times (cap {self.config.max_n_evo})",
                        "depth",
                    )
                )
                continue
            assert g.grasp is not None
            kept.append(
                GraspTemplate(
                    hand=g.hand,
                    grasp_type=g.grasp_type,
                    name=f"{g.template}+{g.id}",
                    joints=dict(zip(g.joint_names, g.grasp.qpos.tolist(), strict=True)),
                    contacts=make_template().contacts,
                    n_evo=g.n_evo + 1,
                    parent=g.template,
                    source=f"evolved:{g.id}",
                )
            )
        return StageResult.from_items(self.kind, self.name, batch, kept, drops, one_to_one=False)


TOY_STAGES = (ToyAligner, ToyRefiner, ToyValidator, ToyEvolver)


def make_candidates() -> list[AlignmentCandidate]:
    """Candidates the toy aligner keeps for a small request (deterministic)."""
    return ToyAligner({"seed": 3}).run(make_request(40)).output.candidates()
