"""``validate:gravity_first``: a gravity-only hold test, then another registered validator."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from pydantic import Field

from dexonomy_core.errors import ConfigError
from dexonomy_core.records import Grasp, RefinedGrasp, StageVerdict, ValidationResult
from dexonomy_core.stages import BaseStage, Drop, RunContext, StageConfig, StageResult


class GravityFirstConfig(StageConfig):
    """Configuration of ``validate:gravity_first``.

    Attributes:
        then: the registered validator that judges the grasps that hold under gravity.
        then_config: its config (``friction`` and ``jobs`` are passed on from here).
        hold_s: seconds of simulated time under gravity alone.
        max_drop_m: the object may move at most this far, metres.
        friction: ``normal`` or ``hard`` (both tests).
        jobs: worker processes of the ``then`` validator.
    """

    then: str = "mujoco"
    then_config: dict[str, Any] = Field(default_factory=dict)
    hold_s: float = Field(0.5, gt=0)
    max_drop_m: float = Field(0.02, gt=0)
    friction: Literal["normal", "hard"] = "normal"
    jobs: int = Field(1, ge=1)


class GravityFirstValidator(BaseStage[Sequence[RefinedGrasp], list[Grasp]]):
    """Drop grasps that let the object fall under gravity; judge the rest with ``then``."""

    kind = "validate"
    name = "gravity_first"
    Config = GravityFirstConfig

    def __init__(self, config: Any = None) -> None:
        super().__init__(config)
        self._then: Any = None
        self._scenes: dict[tuple[str, float], Any] = {}

    def open(self, context: RunContext) -> None:
        super().open(context)
        if context.registries is None:
            raise ConfigError("validate:gravity_first needs the run's registries", "run it in a pipeline")
        cfg: GravityFirstConfig = self.config
        factory = context.registries.stages.get_stage("validate", cfg.then)
        self._then = factory({**cfg.then_config, "friction": cfg.friction, "jobs": cfg.jobs})
        self._then.open(context)

    def close(self) -> None:
        if self._then is not None:
            self._then.close()

    def _scene(self, r: RefinedGrasp) -> Any:
        from dexonomy_core.sim.scene import (
            ContactOptions,
            SolverOptions,
            build_scene,
            friction_preset,
            load_convex_pieces,
        )

        key = (r.object_id, float(r.object_scale))
        if key not in self._scenes:
            assert self.context is not None
            folder = self.context.object_folder(r.object_id)
            if folder is None:
                raise ConfigError(f"object {r.object_id!r} is not in the run", "run it in a pipeline")
            self._scenes[key] = build_scene(
                self.context.hand,
                load_convex_pieces(folder, r.object_scale),
                contact=ContactOptions(friction=friction_preset(self.config.friction)),
                solver=SolverOptions(gravity=(0.0, 0.0, -9.81)),
            )
        return self._scenes[key]

    def drop_under_gravity(self, r: RefinedGrasp) -> float:
        """How far (metres) the object moves in ``hold_s`` with gravity as the only load."""
        scene = self._scene(r)
        data = scene.make_data()
        assert r.grasp is not None and r.squeeze is not None
        scene.set_hand(data, np.asarray(r.grasp.root_pose), np.asarray(r.grasp.qpos))
        scene.set_object_pose(data, np.asarray(r.T_world_obj))
        data.ctrl[:] = scene.actuator_targets(np.asarray(r.squeeze.qpos))
        import mujoco

        start = scene.object_pose(data)[:3].copy()
        for _ in range(round(self.config.hold_s / scene.model.opt.timestep)):
            mujoco.mj_step(scene.model, data)
        return float(np.linalg.norm(scene.object_pose(data)[:3] - start))

    def run(self, batch: Sequence[RefinedGrasp]) -> StageResult[list[Grasp]]:
        t0 = time.perf_counter()
        if batch and self._then is None:
            raise ConfigError(
                "validate:gravity_first was not opened", "run it in a pipeline (it needs the run)"
            )
        holding: list[RefinedGrasp] = []
        drops: list[Drop] = []
        limit = self.config.max_drop_m
        for r in batch:
            if r.grasp is None or r.squeeze is None:
                drops.append(Drop(r.id, "input: the grasp has no grasp or squeeze pose", "input"))
                continue
            moved = self.drop_under_gravity(r)
            if moved <= limit:
                holding.append(r)
                continue
            reason = f"moved {moved * 100:.1f} cm under gravity alone (limit {limit * 100:g} cm)"
            failed = Grasp(
                **r.attempt(), T_world_obj=r.T_world_obj, joint_names=r.joint_names,
                pregrasp=r.pregrasp, grasp=r.grasp, squeeze=r.squeeze, contacts=r.contacts,
                verdicts=(StageVerdict(self.kind, self.name, False, reason, "gravity"),),
                validation=ValidationResult(id=r.id, success=False, reason=reason, friction=self.config.friction),
            )  # fmt: skip
            drops.append(Drop(r.id, reason, "gravity", failed))
        gravity_s = time.perf_counter() - t0
        judged = self._then.run(holding) if holding else None
        kept = list(judged.output) if judged is not None else []
        drops += list(judged.drops) if judged is not None else []
        order = {r.id: i for i, r in enumerate(batch)}
        drops.sort(key=lambda d: order[d.id])
        timings = {"gravity": gravity_s, **(judged.timings if judged is not None else {})}
        return StageResult.from_items(self.kind, self.name, batch, kept, drops, timings=timings)
