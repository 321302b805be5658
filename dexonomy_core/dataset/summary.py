"""``RUN_DIR/summary.json``: the run's metrics, counts and timings, computed from its dataset.

Every metric comes from :mod:`dexonomy_core.metrics` (defined once). Rates are fractions in
[0, 1]; lengths in millimetres; contact metrics (CLN, CDC, PD, SPD) and diversity are over the
*successful* grasps; undefined values (no successes, no timing) are ``None`` (JSON ``null``).

Where the numbers come from (see docs/dataset.md):

* ``attempts`` / ``successes`` / per-type counts: one record per attempt (a candidate the
  alignment stage handed on), ``success`` = validated and no stage dropped it;
* ``attempts_requested``: ``meta["attempts_requested"]``, else ``object-scales ×
  meta["attempts_per_object_scale"]`` (object-scales: ``meta["object_scales"]`` — a count or a
  list — else those the dataset tried);
* ``osr``: object-scales with a success / object-scales tried (every committed unit's
  object-scale counts as tried, even one whose alignment handed nothing on);
* ``stage_counts`` / ``seconds_by_stage`` / ``peak_rss_mb``: summed (max for memory) over the
  units' ``stats`` the orchestrator wrote; without them, stage counts come from the verdicts;
* ``hand``, ``type``, ``friction``, ``seed``, ``versions``: the run meta (manifest), overridable.
"""

from __future__ import annotations

import json
import math
import os
from collections import Counter, defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core import metrics as M
from dexonomy_core.dataset.reader import RunDataset, load_run
from dexonomy_core.dataset.schema import DatasetError, UnitKey, UnitPayload, encode_units

SUMMARY_KEYS = (
    "attempts_requested",
    "attempts",
    "successes",
    "gsr",
    "gsr_requested",
    "osr",
    "cln_mean",
    "cdc_median_mm",
    "cdc_mean_mm",
    "pd_max_mm",
    "pd_mean_mm",
    "spd_max_mm",
    "diversity",
    "stage_counts",
    "seconds_by_stage",
    "attempts_per_second",
    "validated_per_second",
    "peak_rss_mb",
    "hand",
    "type",
    "friction",
    "seed",
    "versions",
    "per_type",
)
"""Keys every summary has (issue 5); a summary has a few more (``validated``, ``objects_tried``...)."""

PER_TYPE_KEYS = ("attempts", "successes", "gsr", "gsr_requested", "osr", "cln_mean")

METRIC_KEYS = {"cln": "cln", "cdc": "cdc_mm", "pd": "pd_mm", "spd": "spd_mm"}
"""Names of the per-grasp metrics in ``Grasp.metrics`` (docs/protocol.md)."""


def peak_rss_mb() -> float:
    """Peak resident memory of this process and of its largest finished child, MB (Linux ``ru_maxrss``).

    For the orchestrator to put into each unit's ``stats["peak_rss_mb"]``.
    """
    import resource

    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    kids = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(own, kids) / 1024.0


def _clean(x: float | None) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass
class SummaryRows:
    """What a summary needs of a dataset: each attempt's outcome, type and object-scale, and
    the metrics and pose features of the successes only — a build is summarised one run at a
    time and holds no record.

    Attributes:
        success, grasp_type, object_id, object_scale, hand, failed_stage: (N,) per attempt.
        validated: attempts that reached validation.
        frictions: validation friction names seen.
        ok_metrics: metric name -> (successes,) values, NaN where a success lacks it.
        ok_features: (successes, d) diversity features; None if one lacks a grasp pose or the
            successes' hands differ in joints.
        verdicts: per ``stage:name`` label, attempts in and passed (for runs without unit stats).
    """

    success: np.ndarray
    grasp_type: np.ndarray
    object_id: np.ndarray
    object_scale: np.ndarray
    hand: np.ndarray
    failed_stage: np.ndarray
    validated: int
    frictions: set[str]
    ok_metrics: dict[str, np.ndarray]
    ok_features: np.ndarray | None
    verdicts: dict[str, dict[str, int]]


def summary_rows(cols: Mapping[str, np.ndarray]) -> SummaryRows:
    """The rows a summary needs, from a dataset's columns (:attr:`RunDataset.columns`)."""
    success = np.asarray(cols["success"], dtype=bool)
    ok = np.flatnonzero(success)
    names = [str(m) for m in cols["metric_names"]]
    ok_metrics = {}
    for j, name in enumerate(names):
        v = np.asarray(cols["metrics"][ok, j], dtype=float)
        ok_metrics[name] = np.where(cols["metrics_present"][ok, j], v, np.nan)
    features = None
    if len(ok) and bool(cols["grasp.present"][ok].all()):
        from dexonomy_core.so3 import pose_inverse, pose_multiply

        T = pose_multiply(pose_inverse(cols["T_world_obj"][ok]), cols["grasp.root_pose"][ok])
        features = M.diversity_features(T[:, :3], T[:, 3:], cols["grasp.qpos"][ok])
    elif not len(ok):
        features = np.zeros((0, 0))
    verdicts: dict[str, dict[str, int]] = {}
    labels = np.char.add(
        np.char.add(np.asarray(cols["verdict.stage"]).astype(str), ":"),
        np.asarray(cols["verdict.name"]).astype(str),
    )
    passed = np.asarray(cols["verdict.passed"], dtype=bool)
    for label in np.unique(labels):
        rows = labels == label
        verdicts[str(label)] = {"in": int(rows.sum()), "out": int(passed[rows].sum())}
    return SummaryRows(
        success=success,
        grasp_type=np.asarray(cols["grasp_type"]).astype(str),
        object_id=np.asarray(cols["object_id"]).astype(str),
        object_scale=np.round(np.asarray(cols["object_scale"], dtype=float), 6),
        hand=np.asarray(cols["hand"]).astype(str),
        failed_stage=np.asarray(cols["failed_stage"]).astype(str),
        validated=int(np.count_nonzero(cols["validation.present"])),
        frictions={str(f) for f in np.asarray(cols["validation.friction"]).astype(str) if f},
        ok_metrics=ok_metrics,
        ok_features=features,
        verdicts=verdicts,
    )


def _concat(parts: Sequence[SummaryRows]) -> SummaryRows:
    """The rows of several datasets, as one."""
    if len(parts) == 1:
        return parts[0]
    names = sorted({n for p in parts for n in p.ok_metrics})
    feats = [p.ok_features for p in parts if p.success.any()]
    features: np.ndarray | None = None
    if not feats:
        features = np.zeros((0, 0))
    elif all(f is not None for f in feats) and len({f.shape[1] for f in feats if f is not None}) == 1:
        features = np.concatenate([f for f in feats if f is not None])
    verdicts: dict[str, dict[str, int]] = {}
    for p in parts:
        for label, c in p.verdicts.items():
            acc = verdicts.setdefault(label, {"in": 0, "out": 0})
            acc["in"] += c["in"]
            acc["out"] += c["out"]
    return SummaryRows(
        **{k: np.concatenate([getattr(p, k) for p in parts]) for k in ("success", "object_scale")},
        **{
            k: np.concatenate([getattr(p, k).astype(object) for p in parts]).astype(str)
            for k in ("grasp_type", "object_id", "hand", "failed_stage")
        },
        validated=sum(p.validated for p in parts),
        frictions=set().union(*(p.frictions for p in parts)),
        ok_metrics={
            n: np.concatenate([p.ok_metrics.get(n, np.full(int(p.success.sum()), np.nan)) for p in parts])
            for n in names
        },
        ok_features=features,
        verdicts=verdicts,
    )


def _as_dataset(
    run: str | os.PathLike[str] | RunDataset | Sequence[Any],
) -> tuple[RunDataset | None, SummaryRows, list[dict[str, Any]], dict[str, Any], set[tuple[str, float]]]:
    """(the dataset when there is one, its rows, unit stats, meta, object-scales tried); a
    sequence of run folders is read one run at a time, its meta left out."""
    if isinstance(run, (str, os.PathLike)):
        run = load_run(run)
    if isinstance(run, RunDataset):
        tried = {(o, round(float(s), 6)) for o, s in (u.key.object_scale for u in run.units)}
        return run, summary_rows(run.columns), [u.stats for u in run.units], run.meta, tried
    items: list[Any] = list(run)
    if items and all(isinstance(r, (str, os.PathLike)) for r in items):
        parts, stats, tried = [], [], set()
        for folder in items:  # each run's columns are dropped with it before the next is read
            ds = load_run(folder)
            parts.append(summary_rows(ds.columns))
            stats += [u.stats for u in ds.units]
            tried |= {(o, round(float(s), 6)) for o, s in (u.key.object_scale for u in ds.units)}
        return None, _concat(parts), stats, {}, tried
    keyed = [UnitPayload(UnitKey(g.object_id, g.object_scale), (g,)) for g in items]
    cols = encode_units(keyed) if keyed else None
    if cols is None:
        raise DatasetError(
            "no records to summarise", "pass a run folder or a non-empty list of Grasp records"
        )
    tried = {(g.object_id, round(float(g.object_scale), 6)) for g in items}
    return None, summary_rows(cols), [], {}, tried


def _taxonomy_order(slug: str) -> tuple[float, str]:
    """Numbered types in number order (``2_...`` before ``10_...``), then the others by name."""
    head = slug.split("_", 1)[0]
    return (float(head) if head.isdigit() else float("inf"), slug)


def summarise_run(
    run: str | os.PathLike[str] | RunDataset | Sequence[Any],
    *,
    meta: Mapping[str, Any] | None = None,
    attempts_requested: int | None = None,
) -> dict[str, Any]:
    """The summary of a run (the keys of :data:`SUMMARY_KEYS`, plus a few more).

    Args:
        run: a run folder, a :class:`RunDataset`, a sequence of Grasp records, or a sequence of
            run folders (summarised as one, one run's columns in memory at a time).
        meta: overrides of the run meta (``hand``, ``type``, ``friction``, ``seed``, ``versions``,
            ``attempts_per_object_scale``, ``object_scales``, ``attempts_requested``,
            ``attempts_requested_by_type``, ``peak_rss_mb``, ``seconds_by_stage``,
            ``stage_counts``).
        attempts_requested: override of ``attempts_requested``.

    Returns:
        Plain-JSON dict; rates in [0, 1], lengths in mm, ``None`` where undefined.
    """
    ds, rows_, unit_stats, run_meta, tried = _as_dataset(run)
    meta = {**run_meta, **dict(meta or {})}
    N = len(rows_.success)
    success = rows_.success
    grasp_type = rows_.grasp_type
    objects = list(zip(rows_.object_id, rows_.object_scale.tolist(), strict=True))
    tried |= {(o, float(s)) for o, s in objects}

    n_object_scales, attempts_requested = _requests(meta, tried, attempts_requested)
    successes = int(success.sum())

    # ---- contact metrics over successes
    ok_types = grasp_type[success]

    def metric(key: str, of_type: str | None = None) -> np.ndarray:
        """A metric's finite values over the successes (of one type)."""
        v = rows_.ok_metrics.get(key, np.zeros(len(ok_types)))
        v = v if of_type is None else v[ok_types == of_type]
        return v[np.isfinite(v)]

    ok_rows = np.flatnonzero(success)
    contact = M.summarise_contact_metrics(
        metric("cln").tolist(), metric("cdc_mm").tolist(), metric("pd_mm").tolist(), metric("spd_mm").tolist()
    )

    feats = rows_.ok_features
    diversity = _clean(M.diversity(feats)) if feats is not None and len(feats) >= 2 else None
    stage_counts, seconds, rss = _stage_totals(unit_stats, rows_.verdicts, meta)
    synth_s = sum(v for k, v in seconds.items() if k.split(":", 1)[0] != "validate")
    validate_s = sum(v for k, v in seconds.items() if k.split(":", 1)[0] == "validate")
    validated = rows_.validated

    # ---- per type
    type_out, slugs = _type_field(meta.get("type"), grasp_type)
    by_type_req = meta.get("attempts_requested_by_type") or {}
    per_type: dict[str, dict[str, Any]] = {}
    for slug in slugs:
        req = by_type_req.get(slug)
        if req is None and attempts_requested is not None and slugs:
            req = attempts_requested / len(slugs)
        cln = metric("cln", slug)
        per_type[slug] = _type_counts(grasp_type == slug, success, objects, tried, req, cln)

    friction = meta.get("friction")
    if friction is None:
        seen = sorted(rows_.frictions)
        friction = seen[0] if len(seen) == 1 else (seen or None)

    summary: dict[str, Any] = {
        "attempts_requested": attempts_requested,
        "attempts": N,
        "successes": successes,
        "gsr": M.grasp_success_rate(successes, N),
        "gsr_requested": (successes / attempts_requested) if attempts_requested else None,
        "osr": M.object_success_rate(
            [(f"{o}@{s}", False) for o, s in tried]
            + [(f"{objects[i][0]}@{objects[i][1]}", True) for i in ok_rows]
        ),
        "cln_mean": _clean(contact.cln_mean),
        "cdc_median_mm": _clean(contact.cdc_median_mm),
        "cdc_mean_mm": _clean(contact.cdc_mean_mm),
        "pd_max_mm": _clean(contact.pd_max_mm),
        "pd_mean_mm": _clean(contact.pd_mean_mm),
        "spd_max_mm": _clean(contact.spd_max_mm),
        "spd_mean_mm": _clean(contact.spd_mean_mm),
        "diversity": diversity,
        "stage_counts": stage_counts,
        "seconds_by_stage": dict(seconds),
        "attempts_per_second": (N / synth_s) if synth_s > 0 else None,
        "validated": validated,
        "validated_per_second": (validated / validate_s) if validate_s > 0 else None,
        "peak_rss_mb": max(rss) if rss else None,
        "hand": meta.get("hand") or (ds.hand if ds is not None else None) or _only(rows_.hand),
        "type": type_out,
        "friction": friction,
        "seed": meta.get("seed"),
        "versions": dict(meta.get("versions") or {}),
        "per_type": per_type,
        "per_hand_type": _per_hand_type(rows_),
        "units_finished": len(ds.units) if ds is not None else None,
        "units_planned": meta.get("units_planned", _units_planned_from_config(ds, n_object_scales)),
        "objects_tried": len(tried),
        "objects_succeeded": len({objects[i] for i in ok_rows}),
        "per_object_scale": _per_object_scale(tried, objects, success),
        "failed_at": dict(Counter(str(s) for s in rows_.failed_stage if s)),
        "contact_metrics_over": "successes",
        "seconds_total": _seconds_total(ds),
        "processes": len((ds.manifest.get("sessions") or []) if ds is not None else []) or None,
    }
    return summary


def _requests(
    meta: Mapping[str, Any], tried: set[tuple[str, float]], attempts_requested: int | None
) -> tuple[int, int | None]:
    """(object-scales planned, attempts requested) from the run meta (module docstring)."""
    object_scales = meta.get("object_scales")
    n_object_scales = (
        int(object_scales)
        if isinstance(object_scales, (int, float))
        else len(object_scales)
        if isinstance(object_scales, (list, tuple))
        else len(tried)
    )
    if attempts_requested is None:
        attempts_requested = meta.get("attempts_requested")
    if attempts_requested is None and meta.get("attempts_per_object_scale") is not None:
        attempts_requested = n_object_scales * int(meta["attempts_per_object_scale"])
    return n_object_scales, attempts_requested


def _type_field(type_meta: Any, grasp_type: np.ndarray) -> tuple[dict[str, Any], list[str]]:
    """The summary's ``type`` (what was asked, from the run meta) and every slug to report."""
    if not isinstance(type_meta, Mapping):
        seen = sorted(set(grasp_type.tolist()))
        return {"id": type_meta, "slugs": seen}, sorted(seen, key=_taxonomy_order)
    slugs_meta = [str(s) for s in type_meta.get("slugs", [])]
    type_out = {
        "id": type_meta.get("id", type_meta.get("given")),
        "slugs": slugs_meta,
        "skipped_without_templates": list(type_meta.get("skipped_without_templates", [])),
    }
    return type_out, sorted(set(slugs_meta) | set(grasp_type.tolist()), key=_taxonomy_order)


def _type_counts(
    of_type: np.ndarray,
    success: np.ndarray,
    objects: list[tuple[str, float]],
    tried: set[tuple[str, float]],
    requested: float | None,
    cln: np.ndarray,
) -> dict[str, Any]:
    """One type's entry of ``per_type`` (:data:`PER_TYPE_KEYS`)."""
    rows = np.flatnonzero(of_type)
    ok = rows[success[rows]]
    return {
        "attempts": len(rows),
        "successes": len(ok),
        "gsr": M.grasp_success_rate(len(ok), len(rows)),
        "gsr_requested": (len(ok) / requested) if requested else None,
        "osr": M.object_success_rate(
            [(f"{o}@{s}", False) for o, s in tried] + [(f"{objects[i][0]}@{objects[i][1]}", True) for i in ok]
        ),
        "cln_mean": _clean(float(np.mean(cln))) if len(cln) else None,
    }


def _per_hand_type(rows: SummaryRows) -> dict[str, dict[str, int]]:
    """``hand/type`` -> attempts and successes."""
    keys, which = np.unique(np.char.add(np.char.add(rows.hand, "/"), rows.grasp_type), return_inverse=True)
    tries = np.bincount(which, minlength=len(keys))
    oks = np.bincount(which, rows.success, minlength=len(keys))
    return {
        str(k): {"attempts": int(t), "successes": int(o)} for k, t, o in zip(keys, tries, oks, strict=True)
    }


def _stage_totals(
    unit_stats: Sequence[Mapping[str, Any]],
    verdicts: Mapping[str, Mapping[str, int]],
    meta: Mapping[str, Any],
) -> tuple[dict[str, dict[str, int]], dict[str, float], list[float]]:
    """Items in / out and seconds per stage, and the peak RSS of each unit: from the units'
    statistics, else counted from the verdicts; the run meta's values win."""
    stage_counts: dict[str, dict[str, int]] = {}
    seconds: dict[str, float] = defaultdict(float)
    rss = [float(s["peak_rss_mb"]) for s in unit_stats if s.get("peak_rss_mb") is not None]
    have_counts = False
    for s in unit_stats:
        for stage, c in (s.get("stage_counts") or {}).items():
            have_counts = True
            acc = stage_counts.setdefault(stage, {"in": 0, "out": 0})
            acc["in"] += int(c.get("in", 0))
            acc["out"] += int(c.get("out", 0))
        for stage, sec in (s.get("seconds_by_stage") or {}).items():
            seconds[stage] += float(sec)
    if not have_counts:
        stage_counts = {label: dict(c) for label, c in verdicts.items()}
    if meta.get("stage_counts"):
        stage_counts = {k: dict(v) for k, v in meta["stage_counts"].items()}
    if meta.get("seconds_by_stage"):
        seconds = defaultdict(float, {k: float(v) for k, v in meta["seconds_by_stage"].items()})
    if meta.get("peak_rss_mb") is not None:
        rss.append(float(meta["peak_rss_mb"]))
    return stage_counts, seconds, rss


def _seconds_total(ds: Any) -> float | None:
    """Wall seconds of every process that wrote the run (from the writer's sessions), like
    ``seconds_by_stage``, which sums the units of every process."""
    sessions = (ds.manifest.get("sessions") or []) if ds is not None else []
    return round(sum(float(s.get("seconds", 0.0)) for s in sessions), 3) if sessions else None


def _per_object_scale(
    tried: set[tuple[str, float]], objects: list[tuple[str, float]], success: np.ndarray
) -> list[dict[str, Any]]:
    """One row per object-scale tried, sorted: ``object``, ``scale``, ``attempts`` (candidates the
    alignment handed on; 0 where it found none) and ``successes`` — where the OSR is lost."""
    attempts: Counter[tuple[str, float]] = Counter()
    ok: Counter[tuple[str, float]] = Counter()
    for key, good in zip(objects, success, strict=True):
        k = (key[0], float(key[1]))
        attempts[k] += 1
        ok[k] += int(good)
    return [
        {"object": o, "scale": s, "attempts": attempts[(o, s)], "successes": ok[(o, s)]}
        for o, s in sorted({(o, float(s)) for o, s in tried} | set(attempts))
    ]


def _units_planned_from_config(ds: RunDataset | None, n_object_scales: int) -> int | None:
    """Units a run plans (object-scales x epochs) from its ``config.json`` (runs whose dataset
    meta predates ``units_planned``); None when unknown."""
    if ds is None:
        return None
    config = ds.folder.parent / "config.json"
    try:
        epochs = int(json.loads(config.read_text())["synth"]["epochs"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return n_object_scales * epochs


def _only(values: np.ndarray) -> str | None:
    seen = sorted({str(v) for v in np.asarray(values).astype(str)})
    return seen[0] if len(seen) == 1 else None


def write_summary(run_dir: str | os.PathLike[str], summary: Mapping[str, Any] | None = None) -> Path:
    """Write ``RUN_DIR/summary.json`` atomically (computing it with :func:`summarise_run` if not given)."""
    from dexonomy_core.dataset.writer import atomic_write_bytes

    run_dir = Path(run_dir)
    data = dict(summary) if summary is not None else summarise_run(run_dir)
    path = run_dir / "summary.json"
    atomic_write_bytes(path, (json.dumps(data, indent=2, allow_nan=False) + "\n").encode())
    return path
