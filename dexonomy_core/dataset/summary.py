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


def _as_dataset(
    run: str | os.PathLike[str] | RunDataset | Sequence[Any],
) -> tuple[
    RunDataset | None, dict[str, np.ndarray], list[dict[str, Any]], dict[str, Any], set[tuple[str, float]]
]:
    """(dataset or None, columns, unit stats, meta, object-scales tried)."""
    if isinstance(run, (str, os.PathLike)):
        run = load_run(run)
    if isinstance(run, RunDataset):
        tried = {(o, round(float(s), 6)) for o, s in (u.key.object_scale for u in run.units)}
        return run, run.columns, [u.stats for u in run.units], run.meta, tried
    grasps: list[Any] = list(run)  # Grasp records (mypy 2.5 keeps str in Sequence)
    keyed = [UnitPayload(UnitKey(g.object_id, g.object_scale), (g,)) for g in grasps]
    cols = encode_units(keyed) if keyed else None
    if cols is None:
        raise DatasetError(
            "no records to summarise", "pass a run folder or a non-empty list of Grasp records"
        )
    tried = {(g.object_id, round(float(g.object_scale), 6)) for g in grasps}
    return None, cols, [], {}, tried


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
        run: a run folder, a :class:`RunDataset`, or a sequence of Grasp records.
        meta: overrides of the run meta (``hand``, ``type``, ``friction``, ``seed``, ``versions``,
            ``attempts_per_object_scale``, ``object_scales``, ``attempts_requested``,
            ``attempts_requested_by_type``, ``peak_rss_mb``, ``seconds_by_stage``,
            ``stage_counts``).
        attempts_requested: override of ``attempts_requested``.

    Returns:
        Plain-JSON dict; rates in [0, 1], lengths in mm, ``None`` where undefined.
    """
    ds, cols, unit_stats, run_meta, tried = _as_dataset(run)
    meta = {**run_meta, **dict(meta or {})}
    N = len(cols["id"])
    success = np.asarray(cols["success"], dtype=bool)
    grasp_type = np.asarray(cols["grasp_type"]).astype(str)
    objects = list(
        zip(np.asarray(cols["object_id"]).astype(str), np.round(cols["object_scale"], 6), strict=True)
    )
    tried |= {(o, float(s)) for o, s in objects}

    # ---- requests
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
    successes = int(success.sum())

    # ---- contact metrics over successes
    names = [str(m) for m in cols["metric_names"]]

    def metric(key: str, rows: np.ndarray) -> np.ndarray:
        if key not in names:
            return np.zeros(0)
        j = names.index(key)
        v = cols["metrics"][rows, j][cols["metrics_present"][rows, j]]
        return v[np.isfinite(v)]

    ok_rows = np.flatnonzero(success)
    contact = M.summarise_contact_metrics(
        metric("cln", ok_rows).tolist(),
        metric("cdc_mm", ok_rows).tolist(),
        metric("pd_mm", ok_rows).tolist(),
        metric("spd_mm", ok_rows).tolist(),
    )

    diversity = _diversity(cols, ok_rows)
    stage_counts, seconds, rss = _stage_totals(unit_stats, cols, meta)
    synth_s = sum(v for k, v in seconds.items() if k.split(":", 1)[0] != "validate")
    validate_s = sum(v for k, v in seconds.items() if k.split(":", 1)[0] == "validate")
    validated = int(np.count_nonzero(cols["validation.present"]))

    # ---- per type
    slugs_meta: list[str] = []
    type_meta = meta.get("type")
    if isinstance(type_meta, Mapping):
        slugs_meta = [str(s) for s in type_meta.get("slugs", [])]
    type_out: dict[str, Any] = (
        {
            "id": type_meta.get("id", type_meta.get("given")),
            "slugs": slugs_meta,
            "skipped_without_templates": list(type_meta.get("skipped_without_templates", [])),
        }
        if isinstance(type_meta, Mapping)
        else {"id": type_meta, "slugs": sorted(set(grasp_type.tolist()))}
    )
    slugs = sorted(set(slugs_meta) | set(grasp_type.tolist()), key=_taxonomy_order)
    by_type_req = meta.get("attempts_requested_by_type") or {}
    per_type: dict[str, dict[str, Any]] = {}
    for slug in slugs:
        rows = np.flatnonzero(grasp_type == slug)
        ok = rows[success[rows]]
        req = by_type_req.get(slug)
        if req is None and attempts_requested is not None and slugs:
            req = attempts_requested / len(slugs)
        per_type[slug] = {
            "attempts": len(rows),
            "successes": len(ok),
            "gsr": M.grasp_success_rate(len(ok), len(rows)),
            "gsr_requested": (len(ok) / req) if req else None,
            "osr": M.object_success_rate(
                [(f"{o}@{s}", False) for o, s in tried]
                + [(f"{objects[i][0]}@{objects[i][1]}", True) for i in ok]
            ),
            "cln_mean": _clean(float(np.mean(metric("cln", ok)))) if len(metric("cln", ok)) else None,
        }

    friction = meta.get("friction")
    if friction is None:
        seen = sorted({str(f) for f in np.asarray(cols["validation.friction"]).astype(str) if f})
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
        "hand": meta.get("hand") or (ds.hand if ds is not None else None) or _only(cols["hand"]),
        "type": type_out,
        "friction": friction,
        "seed": meta.get("seed"),
        "versions": dict(meta.get("versions") or {}),
        "per_type": per_type,
        "units_finished": len(ds.units) if ds is not None else None,
        "units_planned": meta.get("units_planned", _units_planned_from_config(ds, n_object_scales)),
        "objects_tried": len(tried),
        "objects_succeeded": len({objects[i] for i in ok_rows}),
        "per_object_scale": _per_object_scale(tried, objects, success),
        "failed_at": dict(Counter(str(s) for s in np.asarray(cols["failed_stage"]).astype(str) if s)),
        "contact_metrics_over": "successes",
        "seconds_total": _seconds_total(ds),
        "processes": len((ds.manifest.get("sessions") or []) if ds is not None else []) or None,
    }
    return summary


def _diversity(cols: Mapping[str, np.ndarray], ok_rows: np.ndarray) -> float | None:
    """Diversity of the successes' grasp poses (hand root in the object frame, and joints)."""
    if len(ok_rows) < 2 or not bool(cols["grasp.present"][ok_rows].all()):
        return None
    from dexonomy_core.so3 import pose_inverse, pose_multiply

    T_obj_root = pose_multiply(pose_inverse(cols["T_world_obj"][ok_rows]), cols["grasp.root_pose"][ok_rows])
    feats = M.diversity_features(T_obj_root[:, :3], T_obj_root[:, 3:], cols["grasp.qpos"][ok_rows])
    return _clean(M.diversity(feats))


def _stage_totals(
    unit_stats: Sequence[Mapping[str, Any]], cols: Mapping[str, np.ndarray], meta: Mapping[str, Any]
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
        off = cols["verdict.offset"]
        for i in range(len(off) - 1):
            for j in range(off[i], off[i + 1]):
                label = f"{cols['verdict.stage'][j]}:{cols['verdict.name'][j]}"
                acc = stage_counts.setdefault(label, {"in": 0, "out": 0})
                acc["in"] += 1
                acc["out"] += int(bool(cols["verdict.passed"][j]))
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
