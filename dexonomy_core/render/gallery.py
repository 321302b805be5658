"""Render templates and a run's best grasp of every type, and the run's contact sheet."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.errors import ConfigError
from dexonomy_core.render.scene import ContactMarker, RenderStyle, SceneObject, render_hand
from dexonomy_core.render.sheet import Tile, contact_sheet

if TYPE_CHECKING:
    from dexonomy_core.dataset import RunDataset
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import Grasp, GraspTemplate

CONTACT_DRAW_DISTANCE_M = 0.002
"""Measured contacts of a grasp farther than this from the object are not drawn."""

PENETRATION_STEP_MM = 0.5
"""Penetrations are compared in steps of this size when choosing the best grasp (then CLN)."""

SHEET_NAME = "contact_sheet.png"


def save_png(image: np.ndarray, path: str | Path) -> Path:
    """Write an (H, W, 3) uint8 RGB image as PNG (parent folders created)."""
    from PIL import Image

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.asarray(image, np.uint8)).save(path, optimize=False)
    return path


# ----------------------------------------------------------------------------- templates


def template_markers(template: GraspTemplate) -> list[ContactMarker]:
    """The template's contacts as markers (link frame, normals out of the hand)."""
    return [
        ContactMarker(c.link, np.asarray(c.point, float), np.asarray(c.normal, float))
        for c in template.contacts
    ]


def render_template(
    hand: LoadedHand, template: GraspTemplate, style: RenderStyle | None = None
) -> np.ndarray:
    """(H, W, 3) uint8: the hand at the template's joints with its contacts and normals."""
    return render_hand(hand, dict(template.joints), contacts=template_markers(template), style=style)


def render_templates(
    hand: LoadedHand,
    name_or_type: str,
    out_dir: str | Path,
    style: RenderStyle | None = None,
    sheet: bool = True,
) -> list[tuple[Path, float]]:
    """One PNG per template matching ``name_or_type`` (a library name or type id, or the path of
    a template file): ``out_dir/<hand>_<template>.png``, and with two or more templates (and
    ``sheet``) a labelled sheet ``out_dir/<hand>_templates.png``.

    Returns:
        (path, seconds to render and write) per template, then the sheet's if written.
    """
    from dexonomy_core.templates import TemplateLibrary, load_template, template_file_path

    path = template_file_path(name_or_type)
    chosen = [load_template(path, hand)] if path else TemplateLibrary(hand).resolve(name_or_type)
    out = []
    tiles = []
    for t in chosen:
        started = time.perf_counter()
        image = render_template(hand, t, style)
        path = save_png(image, Path(out_dir) / f"{hand.name}_{t.name}.png")
        out.append((path, time.perf_counter() - started))
        tiles.append(Tile(image, t.name, f"{t.grasp_type} · {len(t.contacts)} contacts"))
    if sheet and len(tiles) > 1:
        started = time.perf_counter()
        path = Path(out_dir) / f"{hand.name}_templates.png"
        contact_sheet(tiles, title=f"{hand.name} templates: {name_or_type}").save(path)
        out.append((path, time.perf_counter() - started))
    return out


# ----------------------------------------------------------------------------- runs


def _metric(cols: dict[str, np.ndarray], name: str, rows: np.ndarray) -> np.ndarray:
    """(len(rows),) float64 values of one metric (NaN where absent or not recorded)."""
    names = [str(n) for n in cols.get("metric_names", [])]
    if name not in names:
        return np.full(len(rows), np.nan)
    return np.asarray(cols["metrics"], float)[rows, names.index(name)]


def best_rows(dataset: RunDataset, types: list[str] | None = None) -> dict[str, int]:
    """The best validated grasp of every grasp type: slug -> record row.

    Best = success, then lowest penetration depth at the grasp pose (the ``pd_mm`` metric of
    docs/protocol.md, compared in steps of :data:`PENETRATION_STEP_MM`), then highest CLN, then the
    lowest penetration during validation, then the smallest id (deterministic).

    Args:
        dataset: the run's dataset.
        types: only these slugs (default: every type with a success).
    """
    cols = dataset.columns
    ok = np.flatnonzero(np.asarray(cols["success"], bool))
    if not len(ok):
        return {}
    gtypes = np.asarray(cols["grasp_type"]).astype(str)[ok]
    pd = np.nan_to_num(_metric(cols, "pd_mm", ok), nan=np.inf)
    pd_step = np.floor(pd / PENETRATION_STEP_MM)
    cln = np.nan_to_num(_metric(cols, "cln", ok), nan=-np.inf)
    sim_pen = np.nan_to_num(np.asarray(cols["validation.penetration"], float)[ok], nan=np.inf)
    ids = np.asarray(cols["id"]).astype(str)[ok]
    best: dict[str, int] = {}
    for slug in sorted(set(gtypes)):
        if types is not None and slug not in types:
            continue
        sel = np.flatnonzero(gtypes == slug)
        order = sorted(sel, key=lambda k: (pd_step[k], -cln[k], sim_pen[k], ids[k]))
        best[slug] = int(ok[order[0]])
    return best


def grasp_markers(grasp: Grasp) -> list[ContactMarker]:
    """Measured contacts of the grasp that touch the object (within 2 mm), link frame."""
    return [
        ContactMarker(c.link, np.asarray(c.point_link, float), np.asarray(c.normal_link, float))
        for c in grasp.contacts
        if not math.isfinite(c.distance) or c.distance <= CONTACT_DRAW_DISTANCE_M
    ]


def render_grasp(
    hand: LoadedHand, grasp: Grasp, objects_dir: str | Path, style: RenderStyle | None = None
) -> np.ndarray:
    """(H, W, 3) uint8: the grasp pose with its object (query surface at the grasp's scale) and
    contacts.

    Raises:
        ObjectError: the object folder is missing from ``objects_dir``.
        ConfigError: the grasp has no grasp pose.
    """
    from dexonomy_core.objects.folder import load_prepared_object

    if grasp.grasp is None:
        raise ConfigError(f"grasp {grasp.id} has no grasp pose", "render a refined grasp")
    folder = load_prepared_object(Path(objects_dir) / grasp.object_id)
    vertices, faces = folder.query_surface()
    obj = SceneObject(vertices, faces, float(grasp.object_scale), np.asarray(grasp.T_world_obj, float))
    names = grasp.joint_names or tuple(hand.joint_names)
    joints = {str(n): float(q) for n, q in zip(names, grasp.grasp.qpos, strict=True)}
    return render_hand(
        hand, joints, root_pose=grasp.grasp.root_pose, contacts=grasp_markers(grasp), obj=obj, style=style
    )


@dataclass
class RunRender:
    """What :func:`render_run` wrote.

    Attributes:
        images: grasp-type slug -> PNG of its best validated grasp.
        missing: slugs of the run without a validated grasp (empty cells of the sheet).
        sheet: the contact sheet PNG.
        seconds: slug -> seconds to render and write that PNG.
    """

    images: dict[str, Path] = field(default_factory=dict)
    missing: list[str] = field(default_factory=list)
    sheet: Path | None = None
    seconds: dict[str, float] = field(default_factory=dict)


def _type_order(slugs: set[str]) -> list[str]:
    from dexonomy_core.errors import UnknownNameError
    from dexonomy_core.taxonomy import resolve_grasp_type

    def key(slug: str) -> tuple[int, str]:
        try:
            number = resolve_grasp_type(slug).number
        except UnknownNameError:
            number = None
        return (number or 0, slug)

    return sorted(slugs, key=key)


def _run_config(run_dir: Path) -> dict[str, Any]:
    path = run_dir / "config.json"
    if not path.is_file():
        raise ConfigError(f"{run_dir}: no config.json", "give a run folder written by `dexonomy synth --out`")
    return dict(json.loads(path.read_text()).get("synth", {}))


def render_run(
    run_dir: str | Path | Sequence[str | Path],
    out_dir: str | Path,
    *,
    types: str | None = None,
    objects_dir: str | Path | None = None,
    style: RenderStyle | None = None,
    progress: Callable[[str, Path, float], None] | None = None,
) -> RunRender:
    """One PNG per grasp type of a run (its best validated grasp) and ``contact_sheet.png``.

    Args:
        run_dir: the run folder (``config.json`` + ``dataset/``), or several run folders of one
            hand (e.g. one synthesis per grasp type): each type is taken from the first run
            that holds a validated grasp of it.
        out_dir: where ``<slug>.png`` and ``contact_sheet.png`` go.
        types: grasp-type ids for the one resolver (default: every type the runs asked for or
            hold records of).
        objects_dir: prepared objects (default: ``synth.objects_dir`` of each ``config.json``).
        style: image size, camera and colours.
        progress: called with (slug, path, seconds) after each image.

    Raises:
        ConfigError: not a run folder; no type of ``types`` in the runs; runs of several hands.
        DatasetError: a dataset cannot be read.
    """
    from dexonomy_core.dataset import load_run
    from dexonomy_core.hand import load_hand
    from dexonomy_core.taxonomy import resolve_grasp_types

    run_dirs = [Path(run_dir)] if isinstance(run_dir, (str, Path)) else [Path(r) for r in run_dir]
    out_dir = Path(out_dir)
    runs = []
    hand_names = set()
    for rd in run_dirs:
        config = _run_config(rd)
        objects = Path(objects_dir or config.get("objects_dir") or "")
        if not objects.is_dir():
            raise ConfigError(
                f"objects folder {objects} of the run {rd} does not exist", "pass --objects DIR"
            )
        dataset = load_run(rd)
        hand_name = dataset.hand or config.get("hand")
        if not hand_name:
            raise ConfigError(f"{rd}: the run names no hand", "render a run written by `dexonomy synth`")
        hand_names.add(hand_name)
        present = set(np.asarray(dataset.columns["grasp_type"]).astype(str).tolist())
        requested: set[str] = set()
        if config.get("types"):
            requested = {t.slug for t in resolve_grasp_types(str(config["types"]))}
        runs.append((rd, dataset, objects, present | requested))
    if len(hand_names) != 1:
        raise ConfigError(
            f"the runs are of several hands ({', '.join(sorted(hand_names))})", "render one hand at a time"
        )
    hand = load_hand(hand_names.pop())

    wanted: set[str] = set().union(*(r[3] for r in runs))
    if types:
        chosen = {t.slug for t in resolve_grasp_types(types)}
        wanted &= chosen
        if not wanted:
            raise ConfigError(
                f"the run has no grasp of {types}",
                f"its types: {', '.join(_type_order(set().union(*(r[3] for r in runs))))}",
            )
    order = _type_order(wanted)
    best = [best_rows(r[1], order) for r in runs]
    result = RunRender()
    tiles = []
    style = style or RenderStyle()
    for slug in order:
        attempts = successes = 0
        chosen_run = None
        for k, (_rd, dataset, _objects, _w) in enumerate(runs):
            cols = dataset.columns
            all_types = np.asarray(cols["grasp_type"]).astype(str)
            all_ok = np.asarray(cols["success"], bool)
            attempts += int((all_types == slug).sum())
            successes += int((all_ok & (all_types == slug)).sum())
            if chosen_run is None and slug in best[k]:
                chosen_run = k
        if chosen_run is None:
            result.missing.append(slug)
            tiles.append(Tile(None, slug, f"no validated grasp (0/{attempts})"))
            continue
        _rd, dataset, objects, _w = runs[chosen_run]
        started = time.perf_counter()
        grasp = dataset.grasps([best[chosen_run][slug]])[0]
        image = render_grasp(hand, grasp, objects, style)
        path = save_png(image, out_dir / f"{slug}.png")
        seconds = time.perf_counter() - started
        result.images[slug] = path
        result.seconds[slug] = seconds
        metrics = grasp.metrics or {}
        cln, pd = metrics.get("cln"), metrics.get("pd_mm")
        detail = f"{grasp.object_id} {grasp.object_scale * 100:.0f} cm · {successes}/{attempts} ok"
        if cln is not None and math.isfinite(cln):
            detail += f" · CLN {cln:.0f}"
        if pd is not None and math.isfinite(pd):
            detail += f" · PD {pd:.1f} mm"
        tiles.append(Tile(image, slug, detail))
        if progress is not None:
            progress(slug, path, seconds)
    name = run_dirs[0].name if len(run_dirs) == 1 else f"{len(run_dirs)} runs"
    heading = f"{hand.name}: {name} — best validated grasp per type"
    sheet = contact_sheet(tiles, tile_size=(320, 240), title=heading)
    out_dir.mkdir(parents=True, exist_ok=True)
    result.sheet = out_dir / SHEET_NAME
    sheet.save(result.sheet)
    return result
