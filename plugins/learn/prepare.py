"""``dexonomy learn prepare``: a learning set from runs or builds — the successful grasps as
arrays, depth views of each object, and a split by object.

Layout of ``OUT``:

* ``grasps.npz`` — one row per successful grasp: ``object_id``, ``scale`` (m), ``grasp_type``,
  ``template``, ``id``, and ``pregrasp`` / ``grasp`` / ``squeeze`` (rows of 7 + n: the hand
  root's pose in the object frame, m + quaternion w, x, y, z, then the joints in
  ``meta.json``'s ``joint_names`` order, radians);
* ``views/<object_id>.npz`` — ``points`` (V, P, 3) and ``T_obj_cam`` (V, 7) of
  :func:`~dexonomy_plugins.learn.views.render_views`, in the normalised object frame (times the
  grasp's ``scale`` for metres), ``seen`` (V,); reused when the settings match;
* ``split.json`` — ``train`` and ``test`` object ids (never one object in both), with the seed;
* ``meta.json`` — hand, joint names, types, sources, counts and the view settings.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.errors import ConfigError

POSES = ("pregrasp", "grasp", "squeeze")


def _object_folders(source: Path) -> dict[str, Path]:
    """Object id -> prepared folder, from the runs' configs (a build: each unit's)."""
    from dexonomy_core.build import run_folders

    dirs = dict.fromkeys(
        Path(json.loads(config.read_text())["synth"]["objects_dir"])
        for run in run_folders(source)
        if (config := run / "config.json").is_file()
    )  # a build's units share a few folders: each is listed once, in run order
    return {p.name: p for d in dirs if d.is_dir() for p in d.iterdir() if p.is_dir()}


def prepare_learning_set(
    sources: Sequence[str | Path],
    out: str | Path,
    *,
    objects_dir: str | Path | None = None,
    views: int = 8,
    points: int = 1024,
    test_fraction: float = 0.2,
    seed: int = 0,
) -> dict[str, Any]:
    """Write a learning set (module docstring) and return its ``meta.json``.

    Raises:
        ConfigError: a source is not a run or build, the grasps are of several hands, none
            succeeded, or an object's folder is not found.
    """
    from dexonomy_plugins.learn.views import render_views

    from dexonomy_core.build import iter_grasps
    from dexonomy_core.objects.mesh_io import read_obj
    from dexonomy_core.so3 import qpos_in_object_frame

    if not 0.0 <= test_fraction < 1.0:
        raise ConfigError(f"test fraction {test_fraction}", "give a fraction in [0, 1)")
    out = Path(out)
    folders: dict[str, Path] = {}
    rows: dict[str, list[Any]] = {
        k: [] for k in ("id", "object_id", "scale", "grasp_type", "template", *POSES)
    }
    hands: set[str] = set()
    joint_names: tuple[str, ...] = ()
    for source in map(Path, sources):
        folders.update(_object_folders(source))
        for g in iter_grasps(source):
            if not g.success or g.grasp is None:
                continue
            hands.add(g.hand)
            joint_names = joint_names or tuple(g.joint_names)
            rows["id"].append(g.id)
            rows["object_id"].append(g.object_id)
            rows["scale"].append(g.object_scale)
            rows["grasp_type"].append(g.grasp_type)
            rows["template"].append(g.template)
            for label in POSES:
                rows[label].append(qpos_in_object_frame(g.T_world_obj, getattr(g, label).as_qpos()))
    if len(hands) > 1:
        raise ConfigError(
            f"the grasps are of several hands: {', '.join(sorted(hands))}", "prepare one hand at a time"
        )
    if not rows["id"]:
        raise ConfigError("no successful grasp in the sources", "give runs or builds with validated grasps")
    if objects_dir is not None:
        folders.update({p.name: p for p in Path(objects_dir).iterdir() if p.is_dir()})
    ids = sorted(set(rows["object_id"]))
    missing = [
        i for i in ids if not (folders.get(i, Path("/nonexistent")) / "mesh" / "simplified.obj").is_file()
    ]
    if missing:
        raise ConfigError(
            f"no prepared folder for object(s) {', '.join(missing[:5])}",
            "pass --objects with the prepared objects",
        )

    out.mkdir(parents=True, exist_ok=True)
    (out / "views").mkdir(exist_ok=True)
    settings = {"views": views, "points": points, "seed": seed}
    for k, oid in enumerate(ids):
        file = out / "views" / f"{oid}.npz"
        if file.is_file():
            with np.load(file) as old:
                if json.loads(str(old["settings"])) == settings:
                    continue
        vertices, faces = read_obj(folders[oid] / "mesh" / "simplified.obj")
        got = render_views(vertices, faces, views=views, points=points, seed=seed + k)
        tmp = file.with_name(file.stem + ".tmp.npz")
        np.savez_compressed(
            tmp,
            points=np.stack([v.points for v in got]),
            T_obj_cam=np.stack([v.T_obj_cam for v in got]),
            seen=np.array([v.seen for v in got]),
            settings=json.dumps(settings),
        )
        tmp.replace(file)

    order = np.random.default_rng(seed).permutation(len(ids))
    n_test = math.ceil(test_fraction * len(ids)) if test_fraction > 0 and len(ids) > 1 else 0
    test = sorted(ids[i] for i in order[:n_test])
    split = {
        "train": [i for i in ids if i not in test],
        "test": test,
        "seed": seed,
        "test_fraction": test_fraction,
    }
    (out / "split.json").write_text(json.dumps(split, indent=1) + "\n")
    arrays: dict[str, Any] = {k: np.asarray(v) for k, v in rows.items() if k not in POSES}
    arrays.update({k: np.stack(rows[k]) for k in POSES})
    np.savez_compressed(out / "grasps.npz", **arrays)
    meta = {
        "hand": next(iter(hands)),
        "joint_names": list(joint_names),
        "types": sorted(set(rows["grasp_type"])),
        "grasps": len(rows["id"]),
        "objects": len(ids),
        "sources": [str(Path(s).resolve()) for s in sources],
        "views": settings,
        "frames": "poses: hand root in the object frame (m, quat wxyz); views: normalised object frame",
    }
    (out / "meta.json").write_text(json.dumps(meta, indent=1) + "\n")
    return meta
