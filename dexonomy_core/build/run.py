"""Run a build: expand the plan into units, run those not finished with an executor, record each
as it ends, and summarise the whole dataset.

Layout of ``DATASET/``::

    plan.json            the plan as run (a resumed build must have the same plan)
    units.jsonl          one line per unit that ended: its key, result or error (append-only)
    units/<hand>/<type>/<object>/s<scale>_<friction>_seed<seed>/   one `dexonomy synth` run each
    summary.json         attempts, successes and the metrics over every unit (like a run's)
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dexonomy_core.build.executor import ExecutorOptions, UnitOutcome
from dexonomy_core.build.plan import BuildPlan, BuildUnit, expand_units
from dexonomy_core.errors import ConfigError

PLAN_FILE = "plan.json"
UNITS_LOG = "units.jsonl"


@dataclass
class BuildProgress:
    """What a build has done so far (handed to the progress callback after every unit)."""

    units_total: int
    units_done: int = 0
    units_failed: int = 0
    attempts: int = 0
    successes: int = 0
    started: float = field(default_factory=time.monotonic)
    failures: list[str] = field(default_factory=list)

    @property
    def eta_s(self) -> float | None:
        """Seconds left at the rate so far (None before the first unit)."""
        done = self.units_done + self.units_failed
        if not done:
            return None
        return (time.monotonic() - self.started) / done * (self.units_total - done)


def run_unit(unit: dict[str, Any], dataset_dir: str) -> dict[str, Any]:
    """Run (or resume) one unit's synth run; the result is the unit's key and counts. Top-level
    and picklable: executors call it in their workers."""
    from dexonomy_core.synth import SynthConfig, synthesize

    u = _unit_of(unit)
    options = unit.get("synth", {})
    config = SynthConfig(
        **options,
        hand=u.hand,
        types=u.grasp_type,
        objects_dir=u.objects_dir,
        objects=[u.object_id],
        scales=[u.scale],
        attempts=unit["attempts"],
        epochs=unit["epochs"],
        friction=u.friction,  # type: ignore[arg-type]  # checked by the plan
        seed=u.seed,
        evolve=unit["evolve"],
        jobs=1,
        out=str(Path(dataset_dir) / u.folder),
    )
    summary = synthesize(config)
    return {"key": u.key, "attempts": summary["attempts"], "successes": summary["successes"]}


def _work_items(plan: BuildPlan, units: list[BuildUnit], device: str) -> list[dict[str, Any]]:
    synth = {**plan.synth, "device": device}
    common = {"attempts": plan.attempts, "epochs": plan.epochs, "evolve": plan.evolve, "synth": synth}
    return [{**u.to_dict(), **common} for u in units]


def _check_dataset_folder(out: Path, plan: BuildPlan) -> None:
    from dexonomy_core.build.dataset import is_build, read_build_plan

    if is_build(out):
        if read_build_plan(out).fingerprint() != plan.fingerprint():
            raise ConfigError(
                f"{out} holds the build of another plan",
                "give a new --out, or run the plan recorded in its plan.json",
            )
    elif out.exists() and any(out.iterdir()):
        raise ConfigError(f"{out} exists and is not a build folder", "give a new or empty --out folder")


def finished_units(out: Path) -> dict[str, dict[str, Any]]:
    """Key -> result of every unit that ended without error (read from ``units.jsonl``; a
    torn last line of a killed build is skipped)."""
    done: dict[str, dict[str, Any]] = {}
    log = out / UNITS_LOG
    if not log.is_file():
        return done
    for line in log.read_text().splitlines():
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            continue
        if rec.get("result") is not None:
            done[rec["key"]] = rec["result"]
    return done


def _unit_of(item: dict[str, Any]) -> BuildUnit:
    return BuildUnit(**{k: item[k] for k in BuildUnit.__dataclass_fields__})


def _append(out: Path, outcome: UnitOutcome) -> None:
    unit = _unit_of(outcome.unit)
    line = json.dumps({"key": unit.key, "result": outcome.result, "error": outcome.error or None})
    log = out / UNITS_LOG
    torn = False
    if log.is_file() and log.stat().st_size:
        with open(log, "rb") as f:
            f.seek(-1, os.SEEK_END)
            torn = f.read(1) != b"\n"
    with open(log, "a") as f:
        f.write(("\n" if torn else "") + line + "\n")  # a killed build's torn line stays apart
        f.flush()
        os.fsync(f.fileno())


def build(
    plan: BuildPlan,
    out: str | os.PathLike[str],
    *,
    executor: str = "local",
    options: ExecutorOptions | None = None,
    registries: Any = None,
    progress: Callable[[BuildProgress], None] | None = None,
) -> dict[str, Any]:
    """Run (or resume) the build of ``plan`` into ``out``; returns its summary (also written to
    ``out/summary.json``). Units that fail are recorded in ``units.jsonl`` and the build goes on.

    Raises:
        ConfigError: ``out`` holds another plan's build, or the plan names unknown things.
    """
    from dexonomy_core.plugins import or_installed

    regs = or_installed(registries)
    options = options or ExecutorOptions()
    out = Path(out).expanduser().resolve()
    _check_dataset_folder(out, plan)
    units = expand_units(plan, regs)
    factory = regs.executors.get(executor)
    out.mkdir(parents=True, exist_ok=True)
    (out / PLAN_FILE).write_text(json.dumps(plan.model_dump(mode="json"), indent=2) + "\n")
    done = finished_units(out)
    todo = [u for u in units if u.key not in done]
    state = BuildProgress(units_total=len(units), units_done=len(units) - len(todo))
    for result in done.values():
        state.attempts += int(result["attempts"])
        state.successes += int(result["successes"])
    if todo:
        runner = factory(options)
        try:
            for outcome in runner.run(run_unit, _work_items(plan, todo, options.device), str(out)):
                _append(out, outcome)
                if outcome.result is not None:
                    state.units_done += 1
                    state.attempts += int(outcome.result["attempts"])
                    state.successes += int(outcome.result["successes"])
                else:
                    state.units_failed += 1
                    state.failures.append(f"{_unit_of(outcome.unit).key}: {outcome.error}")
                if progress is not None:
                    progress(state)
        finally:
            runner.close()
    from dexonomy_core.build.dataset import summarise_build, write_build_manifest

    write_build_manifest(out)
    summary = summarise_build(out)
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary
