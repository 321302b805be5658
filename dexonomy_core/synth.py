"""The synthesis loop: align → refine → validate → evolve, per object-scale unit and epoch.

Python API (mirrors ``dexonomy synth``)::

    from dexonomy_core.synth import SynthConfig, synthesize
    summary = synthesize(SynthConfig(hand="allegro", types="fingertip", objects_dir="objs",
                                     out="runs/demo", attempts=4, epochs=2))

Units of work are ``(object, scale, epoch)``; each is committed to the run's dataset
(:mod:`dexonomy_core.dataset`) when finished, so a killed run, started again with the same
command, skips every finished unit and loses nothing (``RUN_DIR/config.json`` must match).
The stages are looked up by name in the plugin registries: the core knows none of them.
"""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from dexonomy_core.errors import ConfigError

DEFAULT_SCALES = (0.05, 0.08, 0.11, 0.14, 0.17, 0.20)


class SynthConfig(BaseModel):
    """Every parameter of a synthesis run (written to ``RUN_DIR/config.json``).

    Attributes:
        hand: hand name.
        types: grasp-type ids for the one resolver (``"fingertip"``, ``"17"``, ``"power"``...).
        objects_dir: folder of prepared objects.
        out: the run folder.
        objects: only these object ids (default: all in ``objects_dir``).
        scales: object scales, metres per normalised unit (half the object diagonal).
        attempts: alignment candidates asked for per object-scale over the whole run.
        epochs: the attempts are split over this many epochs; templates evolve in between.
        samples: initial alignment samples per object-scale and epoch (default 256 x the
            attempts of the epoch, between 1024 and 8192; the paper draws ~8k per object).
        friction: validation friction preset, ``normal`` (0.6/0.02) or ``hard`` (0.3/0.002).
        seed: root seed (every unit derives its own).
        jobs: worker processes of the validation.
        device: Warp device of the alignment (``cpu`` or ``cuda``).
        evolve: grow the template library from validated grasps between units.
        validate_batch: validate the refined grasps of consecutive units of an epoch together,
            once they are this many attempts (a GPU validator simulates one call's grasps
            at once); templates then evolve after each such group. 0: each unit alone.
        max_n_evo: only templates with n_evo <= this are sampled and evolved further.
        aligner, refiner, validator, evolver: registered stage names (None: the stage of that
            kind registered as the default on ``device``; the run's config.json records the
            names used).
        align, refine, validate, evolve_config: extra config of each stage.
        sinks: registered sinks the stage outputs go to.
    """

    model_config = ConfigDict(extra="forbid")

    hand: str
    types: str
    objects_dir: str
    out: str
    objects: list[str] | None = None
    scales: list[float] = Field(default_factory=lambda: list(DEFAULT_SCALES))
    attempts: int = Field(20, ge=1)
    epochs: int = Field(1, ge=1)
    samples: int | None = Field(None, ge=1)
    friction: Literal["normal", "hard"] = "normal"
    seed: int = 0
    jobs: int = Field(default_factory=lambda: max(1, os.cpu_count() or 1), ge=1)
    device: str = "cpu"
    evolve: bool = True
    validate_batch: int = Field(0, ge=0)
    max_n_evo: int = Field(2, ge=0)
    aligner: str | None = None
    refiner: str | None = None
    validator: str | None = None
    evolver: str | None = None
    align: dict[str, Any] = Field(default_factory=dict)
    refine: dict[str, Any] = Field(default_factory=dict)
    validate_: dict[str, Any] = Field(default_factory=dict, alias="validate")
    evolve_config: dict[str, Any] = Field(default_factory=dict)
    sinks: list[str] = Field(default_factory=lambda: ["mcap"])

    @field_validator("scales")
    @classmethod
    def _scales(cls, v: list[float]) -> list[float]:
        if not v or not all(math.isfinite(s) and s > 0 for s in v):
            raise ValueError("every scale must be a positive number of metres")
        return [float(s) for s in v]

    @field_validator("device")
    @classmethod
    def _device(cls, v: str) -> str:
        from dexonomy_core.registries import check_device_name

        return check_device_name(v)

    def with_stages(self, registries: Any) -> SynthConfig:
        """This config with every stage named: those left None get the registered default of
        their kind on ``device``."""
        update = {
            f: registries.stages.default_name(kind, self.device)
            for kind, f in _stage_fields().items()
            if getattr(self, f) is None
        }
        return self.model_copy(update=update) if update else self

    def stage_names(self) -> dict[str, str]:
        """Stage kind -> the stage this config names (after :meth:`with_stages`)."""
        names = {kind: getattr(self, f) for kind, f in _stage_fields().items()}
        unnamed = [kind for kind, name in names.items() if name is None]
        if unnamed:
            raise ConfigError(
                f"no {', '.join(unnamed)} stage is named",
                "resolve the defaults with config.with_stages(registries)",
            )
        return names

    def repeatable(self) -> dict[str, Any]:
        """The fields that define the run's results (a resumed run must match them)."""
        data = self.model_dump(by_alias=True)
        for volatile in ("jobs", "sinks"):
            data.pop(volatile, None)
        if not data["validate_batch"]:  # runs from before the option match their config.json
            del data["validate_batch"]
        return data

    def attempts_in_epoch(self, epoch: int) -> int:
        base, extra = divmod(self.attempts, self.epochs)
        return base + (1 if epoch < extra else 0)


def _stage_fields() -> dict[str, str]:
    """Stage kind -> the SynthConfig field naming its stage (the synth option without ``--``)."""
    from dexonomy_core.registries import STAGE_OPTIONS

    return {kind: option.removeprefix("--") for kind, option in STAGE_OPTIONS.items()}


def load_config(values: dict[str, Any]) -> SynthConfig:
    try:
        return SynthConfig.model_validate(values)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err["loc"])
        raise ConfigError(f"synth config: {loc}: {err['msg']}", "see `dexonomy synth --help`") from None


def _unit_seed(seed: int, *parts: Any) -> int:
    import hashlib

    digest = hashlib.sha256(json.dumps([seed, *parts]).encode()).digest()
    return int.from_bytes(digest[:4], "little")


ProgressFn = Callable[[str, int, int], None]


def _has_finished_units(out: Path) -> bool:
    """Whether a run folder holds any committed or recoverable unit (a shard file)."""
    from dexonomy_core.dataset.writer import dataset_dir

    return any(dataset_dir(out).glob("shard-*.npz"))


def _check_run_folder(out: Path, config: SynthConfig) -> str:
    """Refuse a folder that holds another run's finished units; say what to do with it.

    A folder whose ``config.json`` differs but that has no finished unit yet (a run stopped
    during its first unit) is taken over: nothing in it would be lost.

    Returns:
        ``"new"`` (no config.json), ``"resume"`` (this run's) or ``"take_over"``.

    Raises:
        ConfigError: ``out`` holds finished units of a run with another configuration, is a
            file, or is a folder holding other things than a run.
    """
    if out.exists() and not out.is_dir():
        raise ConfigError(
            f"--out {out} is a file, not a folder", "give a new folder (or a run folder to resume)"
        )
    config_path = out / "config.json"
    if not config_path.exists():
        others = sorted(p.name for p in out.iterdir()) if out.is_dir() else []
        if others:
            shown = ", ".join(others[:3]) + (", ..." if len(others) > 3 else "")
            raise ConfigError(
                f"--out {out} holds {len(others)} other entries ({shown}) and no run",
                "give a new or empty folder, or a run folder to resume",
            )
        return "new"
    try:
        previous = json.loads(config_path.read_text()).get("synth")
    except (OSError, json.JSONDecodeError, AttributeError):
        previous = None
    if previous == config.repeatable():
        return "resume"
    if not _has_finished_units(out):
        return "take_over"
    changed = sorted(
        k for k in config.repeatable() if previous is None or previous.get(k) != config.repeatable()[k]
    )
    raise ConfigError(
        f"{out} holds a run with another configuration (differs in: {', '.join(changed)})",
        "use a new --out, or repeat the run with the same parameters to resume it",
    )


MAX_OBJECT_TO_HAND = 3.0
"""An object more than this many times the hand's span across cannot be grasped by it."""


def _check_scales_fit(scales: list[float], hand: Any) -> None:
    """Refuse scales whose objects (``2 * scale`` across) dwarf the hand."""
    span = hand.span_m
    too_big = [s for s in scales if 2 * s > MAX_OBJECT_TO_HAND * span]
    if too_big:
        limit = MAX_OBJECT_TO_HAND * span / 2
        raise ConfigError(
            f"--scales {','.join(f'{s:g}' for s in too_big)}: objects {2 * max(too_big):.2f} m across,"
            f" but hand {hand.name} spans {span:.2f} m",
            f"scales are metres (half the object's diagonal); use scales up to {limit:.2f}, e.g. 0.05,0.08",
        )


def _write_run_config(out: Path, record: dict[str, Any], claim: str) -> None:
    """Write ``RUN_DIR/config.json`` (atomically) as :func:`_check_run_folder`'s ``claim`` says:
    nothing to write on a resume; on a take-over (unless that run is still going) the old
    run's manifest goes too."""
    if claim == "resume":
        return
    out.mkdir(parents=True, exist_ok=True)
    config_path = out / "config.json"
    if claim == "take_over":
        from dexonomy_core.dataset.writer import MANIFEST_NAME, being_written, dataset_dir

        if being_written(out):
            raise ConfigError(
                f"{out} holds a run in progress with another configuration", "wait for it, or use a new --out"
            )
        (dataset_dir(out) / MANIFEST_NAME).unlink(missing_ok=True)
    tmp = config_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(record, indent=2))
    os.replace(tmp, config_path)


def synthesize(
    config: SynthConfig, progress: ProgressFn | None = None, registries: Any = None
) -> dict[str, Any]:
    """Run (or resume) a synthesis and return its summary (also written to ``summary.json``).

    ``registries`` are the plugin registries the stages and sinks are looked up in (default:
    those of the installed plugins, :func:`dexonomy_core.plugins.registries`).

    Raises:
        ConfigError: a bad parameter, or ``out`` holds a run with a different configuration.
    """
    from dexonomy_core.dataset import DatasetWriter, load_run, summarise_run, write_summary
    from dexonomy_core.dataset.schema import UnitKey
    from dexonomy_core.grasp_metrics import GraspMetricsEvaluator
    from dexonomy_core.hand import load_hand
    from dexonomy_core.logging import RunInfo
    from dexonomy_core.objects.folder import prepared_object_records
    from dexonomy_core.pipeline import Pipeline
    from dexonomy_core.stages import RunContext
    from dexonomy_core.templates import TemplateLibrary
    from dexonomy_core.versions import versions

    started = time.perf_counter()
    from dexonomy_core.plugins import or_installed

    regs = or_installed(registries)
    config = config.with_stages(regs)
    out = Path(config.out)
    record = {"synth": config.repeatable(), "versions": versions()}
    claim = _check_run_folder(out, config)  # before loading anything: a mismatch is the cheapest error

    hand = load_hand(config.hand, hands=regs.hands)
    _check_scales_fit(config.scales, hand)
    library = TemplateLibrary(hand, taxonomy=regs.taxonomy)
    slugs, skipped_types = _types_with_templates(config, regs, library)
    objects = prepared_object_records(
        Path(config.objects_dir), ",".join(config.objects) if config.objects else None
    )
    objects_dir = Path(config.objects_dir).resolve()
    stages = _build_stages(config, regs)
    evolving = config.evolve
    run = RunInfo(run_id=out.name, run_dir=out, seed=config.seed, config=record)
    context = RunContext(
        hand=hand,
        templates=library,
        objects=tuple(objects),
        objects_dir=objects_dir,
        seed=config.seed,
        device=config.device,
        registries=regs,
    )
    # an unknown --log name or a stage that breaks the protocol is an error now, before any output
    pipeline = Pipeline(stages, sinks=list(config.sinks), run=run, registries=regs, context=context)

    _write_run_config(out, record, claim)  # the inputs are valid: the folder is now this run's

    meta = {
        "hand": hand.name,
        "type": {"given": config.types, "slugs": slugs, "skipped_without_templates": skipped_types},
        "friction": config.friction,
        "seed": config.seed,
        "versions": record["versions"],
        "attempts_per_object_scale": config.attempts,
        "object_scales": len(objects) * len(config.scales),
        "units_planned": len(objects) * len(config.scales) * config.epochs,
        "attempts_requested": len(objects) * len(config.scales) * config.attempts,
        "attempts_requested_by_type": {s: len(objects) * len(config.scales) * config.attempts for s in slugs},
        "objects_dir": str(objects_dir),
    }
    writer = DatasetWriter(out, meta=meta, flush_units=1)
    # a resumed run gets back the templates it evolved
    if writer.done_keys:
        for t in load_run(out).templates():
            if t.name not in library.names():
                library.add(t)
    evaluator = GraspMetricsEvaluator(hand)

    units = [(e, o, s) for e in range(config.epochs) for o in objects for s in config.scales]
    done = 0
    try:
        with pipeline:
            for group in unit_groups(units, config):
                keys = [UnitKey(obj.id, scale, epoch) for epoch, obj, scale in group]
                done += len(group)
                if all(writer.is_done(k) for k in keys):
                    continue
                if progress:
                    epoch, obj, scale = group[0]
                    more = f" + {len(group) - 1} units" if len(group) > 1 else ""
                    progress(f"epoch {epoch} {obj.id} @ {scale:g} m{more}", done, len(units))
                results = _run_group(pipeline, config, library, slugs, evaluator, group, evolving)
                for key, (grasps, new_templates, stats) in zip(keys, results, strict=True):
                    if not writer.is_done(key):  # a group cut off by a kill is redone whole
                        writer.add_unit(key, grasps, stats=stats, templates=new_templates)
    finally:
        writer.close()

    summary = summarise_run(out)
    summary["seconds_this_process"] = time.perf_counter() - started  # seconds_total: every process
    write_summary(out, summary)
    return summary


def unit_groups(
    units: list[tuple[int, Any, float]], config: SynthConfig
) -> list[list[tuple[int, Any, float]]]:
    """The units validated together: consecutive units of one epoch until they hold
    ``config.validate_batch`` attempts (each unit alone when it is 0). The groups depend on
    the config only, so a resumed run validates (and evolves) as the uninterrupted one."""
    groups: list[list[tuple[int, Any, float]]] = []
    attempts = 0
    for unit in units:
        epoch = unit[0]
        if (
            not groups
            or not config.validate_batch
            or groups[-1][0][0] != epoch
            or attempts >= config.validate_batch
        ):
            groups.append([])
            attempts = 0
        groups[-1].append(unit)
        attempts += config.attempts_in_epoch(epoch)
    return groups


def _types_with_templates(config: SynthConfig, regs: Any, library: Any) -> tuple[list[str], list[str]]:
    """The run's type slugs this hand has templates for, and those it has none for (a group
    such as ``power`` or a list means the types of it the hand has); an error if none."""
    from dexonomy_core.taxonomy import default_taxonomy, resolve_grasp_types

    slugs = [t.slug for t in resolve_grasp_types(config.types, taxonomy=default_taxonomy(regs.taxonomy))]
    if not library.of_types(slugs):
        raise ConfigError(
            f"hand {library.hand.name} has no template of {', '.join(slugs)}",
            "author one with `dexonomy templates new`, or pick a type `dexonomy templates list` shows",
        )
    skipped = [s for s in slugs if not library.of_types([s])]
    return [s for s in slugs if s not in skipped], skipped


def _build_stages(config: SynthConfig, regs: Any) -> list[Any]:
    """The run's align, refine, validate (and evolve) stages, built from the config; the
    aligner first, so that a missing GPU is the first error."""
    per_epoch = max(config.attempts_in_epoch(e) for e in range(config.epochs))
    names = config.stage_names()
    get = regs.stages.get_stage
    stages = [
        get("align", names["align"])(
            {"device": config.device, "dedup_max_per_group": per_epoch, **config.align}
        ),
        get("refine", names["refine"])(dict(config.refine)),
        get("validate", names["validate"])(
            {"friction": config.friction, "jobs": config.jobs, **config.validate_}
        ),
    ]
    if config.evolve:  # an unknown evolver is an error, not a run that silently never evolves
        stages.append(get("evolve", names["evolve"])(dict(config.evolve_config)))
    return stages


def _run_group(
    pipeline: Any,
    config: SynthConfig,
    library: Any,
    slugs: list[str],
    evaluator: Any,
    group: list[tuple[int, Any, float]],
    evolving: bool,
) -> list[tuple[list[Any], list[Any], dict[str, Any]]]:
    """Units of one epoch (:func:`unit_groups`): align → refine each, validate all their
    refined grasps in one call, one Grasp record per attempt, then evolve on their successes
    (new templates join ``library`` and are stored with the group's last unit).

    Returns:
        per unit: its grasps, the templates it evolved, and its stats for the dataset.
    """
    from dexonomy_core.dataset import peak_rss_mb
    from dexonomy_core.pipeline import adapt
    from dexonomy_core.records import AlignmentRequest
    from dexonomy_core.sim.scene import load_convex_pieces

    epoch = group[0][0]
    wanted = config.attempts_in_epoch(epoch)
    if wanted == 0:
        return [([], [], {}) for _ in group]
    chains = []
    for _, obj, scale in group:
        request = AlignmentRequest(
            batch_id=f"e{epoch}:{obj.id}:{scale:g}",
            hand=library.hand.name,
            templates=tuple(library.of_types(slugs, max_n_evo=config.max_n_evo)),
            objects=(obj,),
            scales=(scale,),
            samples=config.samples or min(8192, max(1024, 256 * wanted)),
            seed=_unit_seed(config.seed, obj.id, scale, epoch),
        )
        chains.append(pipeline.run(request, epoch=epoch, kinds=("align", "refine"), take=wanted))
    refined = [g for chain in chains for g in chain.results[1].output]
    validated = pipeline.run_stage("validate", refined, epoch=epoch)

    out: list[tuple[list[Any], list[Any], dict[str, Any]]] = []
    for (_, obj, scale), chain in zip(group, chains, strict=True):
        align_result, refine_result = chain.results
        validate_result = _part_of(validated, refine_result.output)
        candidates = adapt(align_result.output, "refine", wanted)  # what the refine stage was given
        cobj = evaluator.object((obj.id, scale), load_convex_pieces(Path(obj.folder), scale))
        grasps = attempt_records(
            candidates, align_result, refine_result, validate_result, library, evaluator, cobj
        )
        seconds = {r.kind: r.seconds for r in (align_result, refine_result, validate_result)}
        stats = {
            "stage_counts": {
                "align": {"in": align_result.n_in, "out": len(candidates)},
                "refine": {"in": refine_result.n_in, "out": len(refine_result.output)},
                "validate": {"in": validate_result.n_in, "out": len(validate_result.output)},
            },
            "seconds_by_stage": seconds,
            "peak_rss_mb": peak_rss_mb(),
        }
        out.append((grasps, [], stats))

    parents = {t.name: t for t in library}
    evolve_in = [
        g
        for grasps, _, _ in out
        for g in grasps
        if g.success and parents.get(g.template) is not None and parents[g.template].n_evo < config.max_n_evo
    ]
    if evolving and evolve_in:
        evolve_result = pipeline.run_stage("evolve", evolve_in, epoch=epoch)
        new_templates = out[-1][1]
        for t in evolve_result.output:
            if t.name not in library.names():
                library.add(t)
                new_templates.append(t)
        out[-1][2]["seconds_by_stage"]["evolve"] = evolve_result.seconds
    return out


def _part_of(result: Any, inputs: Sequence[Any]) -> Any:
    """The share of a group's validate result that belongs to one unit's refined grasps
    (its seconds shared out by grasps)."""
    from dexonomy_core.stages import StageResult

    ids = {g.id for g in inputs}
    share = len(inputs) / result.n_in if result.n_in else 0.0
    return StageResult(
        kind=result.kind,
        name=result.name,
        output=[g for g in result.output if g.id in ids],
        n_in=len(inputs),
        drops=[d for d in result.drops if d.id in ids],
        seconds=result.seconds * share,
        timings={k: v * share for k, v in result.timings.items()},
    )


def attempt_records(
    candidates: Sequence[Any],
    align_result: Any,
    refine_result: Any,
    validate_result: Any,
    library: Any,
    evaluator: Any,
    cobj: Any,
) -> list[Any]:
    """One :class:`~dexonomy_core.records.Grasp` per attempt, with every stage's verdict: a
    refinement failure keeps its refined record, a validated attempt gets its metrics."""
    from dexonomy_core.records import Grasp, StageVerdict

    refine_drops = {d.id: d for d in refine_result.drops}
    validated = {g.id: g for g in validate_result.output}
    validate_drops = {d.id: d for d in validate_result.drops}
    n_evo = {t.name: t.n_evo for t in library}
    align_ok = StageVerdict("align", align_result.name, True, "")
    grasps = []
    for c in candidates:
        if c.id in refine_drops:
            d = refine_drops[c.id]
            verdicts = (align_ok, StageVerdict("refine", refine_result.name, False, d.reason, d.filter))
            g = Grasp.from_stages(c, n_evo=n_evo.get(c.template, 0), refined=d.record, verdicts=verdicts)
        else:
            refine_ok = StageVerdict("refine", refine_result.name, True, "")
            g = validated.get(c.id) or validate_drops[c.id].record
            g = g.replace(verdicts=(align_ok, refine_ok, *g.verdicts), n_evo=n_evo.get(c.template, 0))
            if g.grasp is not None:
                g = g.replace(
                    metrics=evaluator.evaluate(
                        np.asarray(g.grasp.root_pose),
                        np.asarray(g.grasp.qpos),
                        np.asarray(g.T_world_obj),
                        cobj,
                    )
                )
        grasps.append(g)
    return grasps
