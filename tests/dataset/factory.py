"""Hand-made, seeded Grasp records for the dataset, summary, evolution and export tests."""

from __future__ import annotations

import numpy as np

from dexonomy_core.records import Grasp, HandPose, MeasuredContact, StageVerdict, ValidationResult

JOINTS = tuple(f"j{i}" for i in range(16))
STAGES = (("align", "warp"), ("refine", "mujoco"), ("validate", "mujoco"))


def make_grasp(
    i: int,
    *,
    object_id: str = "box",
    scale: float = 0.08,
    reach: int = 3,
    success: bool = True,
    grasp_type: str = "fingertip",
    template: str = "fingertip_wide",
    n_evo: int = 0,
    metrics: dict[str, float] | None = None,
    seed: int = 0,
    joints: tuple[str, ...] = JOINTS,
) -> Grasp:
    """An attempt that got through ``reach`` stages (1 = dropped at refine, 3 = validated).

    ``success`` only matters when ``reach == 3``. Values are seeded by ``(seed, i)``.
    """
    rng = np.random.default_rng([seed, i])
    q = rng.normal(size=4)
    T_world_obj = np.concatenate([rng.normal(size=3) * 0.1, q / np.linalg.norm(q)])
    verdicts = [StageVerdict("align", "warp", True)]
    refined = reach >= 2
    if reach == 1:
        verdicts.append(
            StageVerdict("refine", "mujoco", False, "index finger 3.1 mm away (limit 2 mm)", "contact")
        )
    else:
        verdicts.append(StageVerdict("refine", "mujoco", True))
    validation = None
    if reach >= 3:
        disp = rng.uniform(0, 0.01, 6)
        validation = (
            ValidationResult(
                f"a{i}", True, disp, rng.uniform(0, 0.1, 6), friction="normal", sim_steps=3000, seconds=0.2
            )
            if success
            else ValidationResult(
                f"a{i}",
                False,
                np.r_[0.07, np.full(5, np.nan)],
                np.full(6, np.nan),
                reason="moved 7.0 cm under +x (limit 5 cm)",
                friction="normal",
                sim_steps=500,
                seconds=0.05,
            )
        )
        verdicts.append(
            StageVerdict(
                "validate",
                "mujoco",
                success,
                "" if success else validation.reason,
                "" if success else "displacement",
            )
        )

    def pose() -> HandPose:
        r = rng.normal(size=4)
        return HandPose(
            np.concatenate([rng.normal(size=3) * 0.1, r / np.linalg.norm(r)]), rng.uniform(-1, 1, len(joints))
        )

    contacts = ()
    if refined:
        contacts = tuple(
            MeasuredContact(
                link=f"link{k}",
                point_link=rng.normal(size=3) * 0.01,
                normal_link=(lambda v: v / np.linalg.norm(v))(rng.normal(size=3)),
                point_obj=rng.normal(size=3) * 0.03,
                distance=float(rng.uniform(-1e-4, 2e-3)),
                normal_force=float(rng.uniform(0, 1)) if k % 2 else float("nan"),
            )
            for k in range(int(rng.integers(1, 5)))
        )
    return Grasp(
        id=f"a{i}",
        hand="allegro",
        object_id=object_id,
        object_scale=scale,
        T_world_obj=T_world_obj,
        template=template,
        grasp_type=grasp_type,
        n_evo=n_evo,
        joint_names=joints if refined else (),
        pregrasp=pose() if refined else None,
        grasp=pose() if refined else None,
        squeeze=pose() if refined else None,
        contacts=contacts,
        metrics=dict(metrics)
        if metrics is not None
        else ({"cln": 4.0, "cdc_mm": 0.2, "pd_mm": 0.0, "spd_mm": 0.0} if refined else {}),
        verdicts=tuple(verdicts),
        validation=validation,
    )
