"""The ``validate:mjwarp`` stage: ``validate:mujoco``'s records and protocol, simulated on MuJoCo Warp."""

from __future__ import annotations

import time
from collections import OrderedDict
from typing import Any

from dexonomy_plugins.validate_mjwarp.config import MjwarpValidateConfig
from dexonomy_plugins.validate_mjwarp.engine import WarpScene, check_device, import_mjwarp
from dexonomy_plugins.validate_mujoco.batch import ValidationJob
from dexonomy_plugins.validate_mujoco.engine import ValidationOutcome
from dexonomy_plugins.validate_mujoco.stage import MujocoValidateStage

from dexonomy_core.errors import DexonomyError


class MjwarpValidateStage(MujocoValidateStage):
    """Validate refined grasps on MuJoCo Warp; see :class:`MjwarpValidateConfig`.

    The same inputs, outputs, drops and filters as ``validate:mujoco`` (whose job building and
    record assembly it inherits); grasps of one (hand, object, scale) are simulated together
    as the worlds of one batch. Building the stage fails with one line when mujoco-warp is
    missing or the device is not there.
    """

    name = "mjwarp"
    Config = MjwarpValidateConfig

    def __init__(self, config: Any = None) -> None:
        super().__init__(config)
        import_mjwarp()
        check_device(self.config.device)
        self._scenes: OrderedDict[tuple[str, str, float], WarpScene] = OrderedDict()

    def close(self) -> None:
        """Free the scenes kept on the device."""
        self._scenes.clear()

    def _workers(self) -> None:
        return None  # one device runs every batch

    def _scene(self, key: tuple[str, str, float]) -> WarpScene:
        if key not in self._scenes:
            self._scenes[key] = WarpScene(self._cache.validator(key), self.config)
            while len(self._scenes) > self._cache.max_scenes:
                self._scenes.popitem(last=False)
        self._scenes.move_to_end(key)
        return self._scenes[key]

    def _outcomes(self, jobs: list[ValidationJob]) -> list[ValidationOutcome]:
        outcomes: list[ValidationOutcome | None] = [None] * len(jobs)
        groups: dict[tuple[str, str, float], list[int]] = {}
        for i, job in enumerate(jobs):
            groups.setdefault(job.scene_key, []).append(i)
        for key, idx in groups.items():
            start, cpu_start = time.perf_counter(), time.process_time()
            items = []
            try:
                validator = self._cache.validator(key)
            except DexonomyError as exc:
                for i in idx:
                    outcomes[i] = ValidationOutcome(success=False, reason=str(exc), filter="input")
                continue
            for i in idx:
                job = jobs[i]
                try:
                    obj, poses = validator.inputs(job.obj_pose, job.pregrasp, job.grasp, job.squeeze)
                except DexonomyError as exc:
                    outcomes[i] = ValidationOutcome(success=False, reason=str(exc), filter="input")
                    continue
                out = validator.precheck(obj, poses)
                outcomes[i] = out
                if out.success:
                    items.append((obj, poses, out))
            if items:
                self._scene(key).run(items)
            wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
            for i in idx:  # the batch's time, shared out over its grasps
                o = outcomes[i]
                assert o is not None
                o.seconds, o.cpu_seconds = wall / len(idx), cpu / len(idx)
        return [o for o in outcomes if o is not None]
