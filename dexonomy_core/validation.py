"""Re-judge grasps with a registered validate stage: a run of ours, or grasp files of another tool.

    from dexonomy_core.validation import validate
    report = validate("out/run", friction="hard", jobs=2, out="out/run_hard")
    print(report.successes, report.success_rate)
    report = validate("bodex/graspdata", hand="allegro", friction="normal")  # DexGraspBench files

Grasps of a run are read from its dataset (:func:`dexonomy_core.dataset.load_run`); files of
other tools through a registered :class:`GraspReader` (``dexonomy_register_grasp_readers``:
the built-in one reads the DexGraspBench format). Either way the records go to the validate
stage registered under ``validator`` (default ``mujoco``), the one ``dexonomy synth`` uses, so a
re-judged grasp meets exactly the run's protocol at the friction asked for.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol

from dexonomy_core.errors import ConfigError, disk_full_error, is_disk_full
from dexonomy_core.records.grasp import Grasp, RefinedGrasp

FILE_CHUNK = 64
"""Records handed to the validate stage per call (progress granularity; the stage's worker
processes are kept between calls)."""
GPU_CHUNK = 4096
"""Records per call for a validator on a GPU, which simulates a call's grasps together."""


@dataclass(frozen=True)
class ReadGrasp:
    """One grasp file as a reader saw it.

    Attributes:
        path: the file.
        id: the grasp's id (its path below the folder given, without suffix).
        record: the grasp as a refined-grasp record (``None`` when ``error`` is set); its
            ``object_id`` names a folder of ``objects_dir``.
        objects_dir: the folder that holds the record's prepared object.
        error: why the file cannot be validated (``""`` when it can).
    """

    path: Path
    id: str
    record: RefinedGrasp | None = None
    objects_dir: Path | None = None
    error: str = ""


class GraspReader(Protocol):
    """A grasp-file format (registered with ``dexonomy_register_grasp_readers``)."""

    force_frame: Literal["world", "object"]
    """The frame whose axes the six test forces follow for grasps of this format."""

    def claims(self, paths: Sequence[Path]) -> bool:
        """Whether these files / folders look like this format (cheap: names, not contents)."""
        ...

    def read(self, paths: Sequence[Path], hand: str) -> list[ReadGrasp]:
        """One entry per grasp file under ``paths``, sorted; a bad file is an entry with
        ``error`` set, never an exception."""
        ...


@dataclass
class ValidationReport:
    """What :func:`validate` found.

    Attributes:
        grasps: one record per grasp judged, in input order, with its ``validation`` outcome
            (failed inputs included, with ``validation.reason`` saying why).
        source: ``"run"`` or the reader's name.
        friction: the friction preset name.
        skipped_rejected_by_refinement: attempts of a run that a refinement filter rejected
            after posing them (not judged unless ``include_rejected``).
        out: the folder written (``None`` if none was asked for).
        paths: grasp id -> the file it was read from (grasp files only; empty for a run).
    """

    grasps: list[Grasp]
    source: str
    friction: str
    skipped_rejected_by_refinement: int = 0
    out: Path | None = None
    paths: dict[str, str] = field(default_factory=dict)

    @property
    def successes(self) -> int:
        return sum(bool(g.validation and g.validation.success) for g in self.grasps)

    @property
    def success_rate(self) -> float:
        return self.successes / len(self.grasps) if self.grasps else float("nan")

    def verdicts(self) -> dict[str, bool]:
        """Grasp id -> success."""
        return {g.id: bool(g.validation and g.validation.success) for g in self.grasps}

    def failures_by_filter(self) -> dict[str, int]:
        """Failed grasps counted by the validate stage's filter (``"input"``: unreadable)."""
        out: dict[str, int] = {}
        for g in self.grasps:
            if g.validation is not None and g.validation.success:
                continue
            name = next((v.filter for v in g.verdicts if v.stage == "validate"), "") or "input"
            out[name] = out.get(name, 0) + 1
        return out


def _as_paths(grasps: str | os.PathLike[str] | Iterable[str | os.PathLike[str]]) -> list[Path]:
    items = [grasps] if isinstance(grasps, (str, os.PathLike)) else list(grasps)
    paths = [Path(p) for p in items]
    missing = [str(p) for p in paths if not p.exists()]
    if missing:
        raise ConfigError(
            f"no such file or folder: {', '.join(missing)}",
            "pass a run folder of `dexonomy synth`, or grasp files / folders of a known format",
        )
    if not paths:
        raise ConfigError("no grasps given", "pass a run folder or grasp files")
    return paths


def is_run_folder(path: Path) -> bool:
    """Whether ``path`` is a run folder of ``dexonomy synth`` (it has a dataset manifest)."""
    return (path / "dataset" / "manifest.json").is_file()


def _run_records(run_dir: Path, include_rejected: bool) -> tuple[list[RefinedGrasp], dict[str, Any], int]:
    """The run's attempts that reached its validation as refined-grasp records, the run's
    synthesis config, and the number of posed attempts a refinement filter rejected."""
    from dexonomy_core.dataset import load_run

    config_file = run_dir / "config.json"
    config = json.loads(config_file.read_text()) if config_file.is_file() else {}
    synth = config.get("synth") or {}
    if not synth.get("objects_dir"):
        raise ConfigError(
            f"{config_file} does not name the objects folder",
            "re-judge a run folder written by `dexonomy synth` (it writes config.json)",
        )
    records, rejected = [], 0
    for g in load_run(run_dir).grasps():
        if g.pregrasp is None or g.grasp is None or g.squeeze is None:
            continue
        if g.validation is None and not include_rejected:  # posed, then rejected by a refinement filter
            rejected += 1
            continue
        records.append(
            RefinedGrasp(
                **g.attempt(),
                T_world_obj=g.T_world_obj,
                joint_names=g.joint_names,
                pregrasp=g.pregrasp,
                grasp=g.grasp,
                squeeze=g.squeeze,
                contacts=g.contacts,
            )
        )
    return records, synth, rejected


def _pick_reader(paths: Sequence[Path], name: str | None, readers: Any) -> tuple[str, GraspReader]:
    if name:
        return name, readers.get(name)
    for entry in readers.entries():
        if entry.item.claims(paths):
            return entry.name, entry.item
    raise ConfigError(
        f"no grasp reader recognises {', '.join(str(p) for p in paths[:3])}",
        f"pass a run folder, or files of a registered format ({', '.join(readers.names()) or 'none'})",
    )


def _input_failure(item: ReadGrasp, hand: str) -> Grasp:
    from dexonomy_core.records.grasp import StageVerdict, ValidationResult
    from dexonomy_core.so3 import IDENTITY_POSE

    return Grasp(
        id=item.id,
        hand=hand,
        object_id="",
        object_scale=float("nan"),
        template="",
        grasp_type="",
        T_world_obj=IDENTITY_POSE.copy(),
        verdicts=(StageVerdict("validate", "input", False, item.error, "input"),),
        validation=ValidationResult(id=item.id, success=False, reason=item.error),
    )


def validate(
    grasps: str | os.PathLike[str] | Iterable[str | os.PathLike[str]],
    *,
    hand: str | None = None,
    friction: str = "normal",
    jobs: int = 1,
    out: str | os.PathLike[str] | None = None,
    include_rejected: bool = False,
    validator: str | None = None,
    reader: str | None = None,
    config: dict[str, Any] | None = None,
    protocol: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    registries: Any = None,
    chunk: int = FILE_CHUNK,
) -> ValidationReport:
    """Judge grasps with a registered validate stage (the protocol of docs/protocol.md).

    Args:
        grasps: a run folder of ``dexonomy synth`` (every attempt that reached the run's
            validation is judged again), or grasp files / folders of a registered format
            (DexGraspBench ``graspdata/<object>/<scale>/<i>.npy``: BODex, DexGraspNet, the
            reference code, ``dexonomy export``).
        hand: the hand of grasp files (a run knows its own).
        friction: ``"normal"`` (0.6 / 0.02) or ``"hard"`` (0.3 / 0.002).
        jobs: worker processes of the validation.
        out: if given, write ``validation.jsonl`` (one line per grasp: id, file, outcome) and
            ``summary.json`` there.
        include_rejected: a run: also judge attempts a refinement filter rejected after posing.
        validator: the registered validate stage (default: the run's, else the one registered
            as the default on the config's ``device``, ``cpu`` if it names none).
        reader: the registered grasp reader for files (default: the first that claims them).
        config: further settings of the validate stage (a run's own are applied first).
        protocol: a named protocol of the validate stage (its config's ``preset``), e.g.
            ``"dexgraspbench"``: DexGraspBench's verdicts; it fixes the settings it names.
        progress: called with (grasps done, grasps in all) after each chunk.
        registries: the plugin registries to find the stage and readers in (default: those of
            the installed plugins).
        chunk: grasps handed to the stage per call (progress granularity; a GPU validator
            batches only what one call gives it).

    Raises:
        ConfigError: a missing path, an unknown stage or format, files without ``hand``.
    """
    from dexonomy_core.plugins import or_installed

    paths = _as_paths(grasps)
    regs = or_installed(registries)
    given = _gather(paths, hand, reader, include_rejected, regs)
    stage_config = given.stage_config
    stage_config.update(config or {})
    stage_config.update(friction=friction, jobs=jobs)
    if protocol is not None:
        stage_config["preset"] = protocol
    validator = (
        validator
        or given.validator
        or regs.stages.default_name("validate", str(stage_config.get("device", "cpu")))
    )
    total = sum(len(records) for _, records in given.groups)
    loaded = _hand_of(hand, given.groups, regs.hands) if total else None
    judged, friction_name = _judge(
        given.groups,
        regs.stages.get_stage("validate", validator),
        stage_config,
        loaded,
        regs,
        chunk,
        progress,
    )
    report = ValidationReport(
        grasps=[judged.get(i) or given.failed[i] for i in given.order],
        source=given.source,
        friction=friction_name or friction,
        skipped_rejected_by_refinement=given.rejected,
        paths=given.file_of,
    )
    if out is not None:
        report.out = Path(out)
        _write(report, report.out, paths, hand, validator)
    return report


@dataclass
class _Inputs:
    """What :func:`validate` was given, read: grasps by objects folder, in the order given."""

    source: str
    groups: list[tuple[Path, list[RefinedGrasp]]]
    order: list[str]
    failed: dict[str, Grasp]
    file_of: dict[str, str]
    rejected: int
    stage_config: dict[str, Any]
    validator: str | None


def _gather(
    paths: list[Path], hand: str | None, reader: str | None, include_rejected: bool, regs: Any
) -> _Inputs:
    """A run's attempts that reached validation, or the grasps of files of a registered format."""
    if len(paths) == 1 and is_run_folder(paths[0]):
        records, synth, rejected = _run_records(paths[0], include_rejected)
        config = {k: v for k, v in (synth.get("validate") or {}).items() if k != "friction"}
        return _Inputs(
            "run", [(Path(synth["objects_dir"]), records)], [r.id for r in records], {}, {}, rejected, config,
            synth.get("validator"),
        )  # fmt: skip
    if not hand:
        raise ConfigError("grasp files do not say which hand they are for", "pass the hand (--hand NAME)")
    source, fmt = _pick_reader(paths, reader, regs.grasp_readers)
    given = _Inputs(source, [], [], {}, {}, 0, {"force_frame": fmt.force_frame}, None)
    by_dir: dict[Path, list[RefinedGrasp]] = {}
    for item in fmt.read(paths, hand):
        given.order.append(item.id)
        given.file_of[item.id] = str(item.path)
        if item.record is None or item.objects_dir is None:
            given.failed[item.id] = _input_failure(item, hand)
        else:
            by_dir.setdefault(item.objects_dir, []).append(item.record)
    given.groups = list(by_dir.items())
    return given


def _judge(
    groups: Sequence[tuple[Path, list[RefinedGrasp]]],
    factory: Any,
    stage_config: Mapping[str, Any],
    loaded: Any,
    regs: Any,
    chunk: int,
    progress: Callable[[int, int], None] | None,
) -> tuple[dict[str, Grasp], str | None]:
    """Each group's grasps through a stage opened on its objects folder, ``chunk`` at a time:
    the judged grasps by id, and the stage's friction name."""
    from dexonomy_core.pipeline import Pipeline
    from dexonomy_core.stages import RunContext, StageResult

    judged: dict[str, Grasp] = {}
    total = sum(len(records) for _, records in groups)
    done = 0
    friction_name = None
    for objects_dir, records in groups:
        if not records:
            continue
        stage = factory(dict(stage_config))
        friction_name = getattr(stage.config, "friction_name", None)
        context = RunContext(hand=loaded, objects_dir=Path(objects_dir).resolve(), registries=regs)
        with Pipeline([stage], registries=regs, context=context) as pipeline:
            for i in range(0, len(records), chunk):
                result: StageResult[list[Grasp]] = pipeline.run_stage(stage, records[i : i + chunk])
                for g in result.output:
                    judged[g.id] = g
                for d in result.drops:
                    judged[d.id] = d.record
                done += result.n_in
                if progress is not None:
                    progress(done, total)
    return judged, friction_name


def _hand_of(hand: str | None, groups: Sequence[tuple[Path, list[RefinedGrasp]]], hands: Any) -> Any:
    """The loaded hand the grasps name (the one given, else the first record's)."""
    from dexonomy_core.hand import load_hand

    name = hand or next((r.hand for _, records in groups for r in records), None)
    if name is None:
        raise ConfigError("no grasp to validate names a hand", "pass the hand (--hand NAME)")
    return load_hand(name, hands=hands)


def _write(report: ValidationReport, out: Path, inputs: list[Path], hand: str | None, validator: str) -> None:
    """``validation.jsonl`` (atomic) and ``summary.json`` into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / "validation.jsonl.tmp"
    lines = []
    for g in report.grasps:
        line: dict[str, Any] = {"id": g.id}
        if g.id in report.paths:
            line["path"] = report.paths[g.id]
        line.update(g.validation.to_dict() if g.validation is not None else {"success": False})
        lines.append(json.dumps(line, allow_nan=True) + "\n")
    text = "".join(lines)
    try:
        tmp.write_text(text)
        os.replace(tmp, out / "validation.jsonl")
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        if is_disk_full(exc):
            raise disk_full_error(out, len(text.encode()) + 4096) from None
        raise
    summary = {
        "inputs": [str(p) for p in inputs],
        "source": report.source,
        "hand": hand or (report.grasps[0].hand if report.grasps else None),
        "validator": validator,
        "friction": report.friction,
        "validated": len(report.grasps),
        "successes": report.successes,
        "success_rate": report.success_rate if report.grasps else None,
        "failures_by_filter": report.failures_by_filter(),
        "skipped_rejected_by_refinement": report.skipped_rejected_by_refinement,
    }
    try:
        (out / "summary.json.tmp").write_text(json.dumps(summary, indent=2, allow_nan=True))
        os.replace(out / "summary.json.tmp", out / "summary.json")
    except OSError as exc:
        (out / "summary.json.tmp").unlink(missing_ok=True)
        if is_disk_full(exc):
            raise disk_full_error(out, 4096) from None
        raise
