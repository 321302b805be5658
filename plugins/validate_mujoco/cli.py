"""``dexonomy validate``: re-judge grasps with the MuJoCo validator.

GRASPS is a run folder of ours (``dexonomy synth``; every attempt that reached the run's
validation is validated again, e.g. at another friction; ``--include-rejected`` also takes the
attempts that a refinement filter rejected after they had their three poses) or a folder /
files in the DexGraspBench format (``graspdata/<object>/<scale>/<i>.npy``, e.g. from BODex,
DexGraspNet or the reference code).
"""

from __future__ import annotations

from pathlib import Path

import typer


def validate_command(
    grasps: list[Path] = typer.Argument(..., help="A run folder, or DexGraspBench .npy files / folders."),
    out: Path = typer.Option(..., "--out", help="Output folder: validation.jsonl and summary.json."),
    hand: str | None = typer.Option(
        None, "--hand", help="The hand (DexGraspBench files; a run knows its own)."
    ),
    friction: str = typer.Option("normal", "--friction", help="normal (0.6/0.02) or hard (0.3/0.002)."),
    jobs: int = typer.Option(1, "--jobs", min=1, help="Worker processes."),
    include_rejected: bool = typer.Option(
        False,
        "--include-rejected",
        help="A run: also validate attempts a refinement filter rejected (they have poses, the run never validated them).",
    ),
) -> None:
    """Validate grasps under the six-force protocol (docs/protocol.md) and write the verdicts."""
    import json

    from rich.console import Console

    from dexonomy_core.errors import ConfigError

    console = Console()
    missing = [str(g) for g in grasps if not g.exists()]
    if missing:
        raise ConfigError(
            f"no such file or folder: {', '.join(missing)}",
            "pass a run folder of `dexonomy synth`, or DexGraspBench .npy files or folders",
        )
    if len(grasps) == 1 and (grasps[0] / "dataset" / "manifest.json").is_file():
        verdicts = validate_run(
            grasps[0], out, friction=friction, jobs=jobs, include_rejected=include_rejected
        )
    else:
        if not hand:
            raise ConfigError("DexGraspBench files do not say which hand they are for", "pass --hand NAME")
        from dexonomy_plugins.validate_mujoco.dexgraspbench import validate_dexgraspbench

        verdicts = [
            v.outcome.success
            for v in validate_dexgraspbench(grasps, hand, friction=friction, jobs=jobs, out_dir=out)
        ]
    n, ok = len(verdicts), sum(bool(v) for v in verdicts)
    console.print(
        f"validated {n} grasps at {friction} friction: {ok} succeeded ({(ok / n if n else 0):.1%}); wrote {out}"
    )
    summary = out / "summary.json"
    if summary.is_file():
        console.print_json(
            json.dumps(
                {k: v for k, v in json.loads(summary.read_text()).items() if not isinstance(v, (dict, list))}
            )
        )


def validate_run(
    run_dir: Path, out: Path, *, friction: str, jobs: int, include_rejected: bool = False
) -> list[bool]:
    """Validate again the attempts of a run that reached its validation; write validation.jsonl.

    Re-judging a run at another friction must judge the grasps the run itself judged: an attempt
    a refinement filter rejected (pre-grasp clearance, quality, penetration) keeps its three poses
    in the dataset but is skipped unless ``include_rejected``."""
    import json
    import os

    import numpy as np
    from dexonomy_plugins.validate_mujoco.batch import ValidationJob, validate_jobs
    from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig

    from dexonomy_core.dataset import load_run
    from dexonomy_core.errors import ConfigError

    config = json.loads((run_dir / "config.json").read_text()) if (run_dir / "config.json").is_file() else {}
    objects_dir = (config.get("synth") or {}).get("objects_dir")
    if not objects_dir:
        raise ConfigError(
            f"{run_dir}/config.json does not name the objects folder", "re-run the synthesis or export it"
        )
    ds = load_run(run_dir)
    jobs_list = []
    rejected = 0
    for g in ds.grasps():
        if g.pregrasp is None or g.grasp is None or g.squeeze is None:
            continue
        if g.validation is None and not include_rejected:  # posed, then rejected by a refinement filter
            rejected += 1
            continue
        jobs_list.append(
            ValidationJob.in_object_frame(
                g.id,
                g.hand,
                str(Path(objects_dir) / g.object_id),
                float(g.object_scale),
                np.asarray(g.T_world_obj),
                g.pregrasp.as_qpos(),
                g.grasp.as_qpos(),
                g.squeeze.as_qpos(),
            )
        )
    cfg = MujocoValidateConfig(friction=friction, jobs=jobs)
    outcomes = validate_jobs(jobs_list, cfg)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / "validation.jsonl.tmp"
    with tmp.open("w") as fh:
        for job, o in zip(jobs_list, outcomes, strict=True):
            fh.write(json.dumps({"id": job.id, **o.to_dict()}, allow_nan=True) + "\n")
    os.replace(tmp, out / "validation.jsonl")
    ok = [o.success for o in outcomes]
    (out / "summary.json").write_text(
        json.dumps(
            {
                "run": str(run_dir),
                "friction": friction,
                "validated": len(ok),
                "skipped_rejected_by_refinement": rejected,
                "successes": int(sum(ok)),
                "success_rate": (sum(ok) / len(ok)) if ok else None,
            },
            indent=2,
        )
    )
    return ok
