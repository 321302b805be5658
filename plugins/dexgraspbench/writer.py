"""Write a run's grasps as DexGraspBench files (the format: :mod:`.format`).

Layout: ``<out>/graspdata/<object_id>/<config>/<i>.npy``, ``<config>`` from
:func:`~.format.config_dirname`, ``i`` counting 0, 1, ... per folder in dataset order;
``<out>/export.json`` maps each file back to its grasp id and records the root frame used.

The grasps are written in the object's frame (the object at the origin in its own orientation,
``obj_pose`` the identity, the hand around it): DexGraspBench pushes along the world axes, so it
pushes every grasp the way our validator did. The root poses go through the hand's
:class:`~.format.RootConvention`; the joints are checked against the hand's MuJoCo joints.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from dexonomy_plugins.dexgraspbench.format import (
    DEXGRASPBENCH_COMMIT,
    FORMAT,
    POSE_LABELS,
    RootConvention,
    config_dirname,
)

from dexonomy_core.dataset import DatasetError, RunDataset, load_run
from dexonomy_core.errors import disk_full_error, is_disk_full
from dexonomy_core.export import ExportReport
from dexonomy_core.so3 import IDENTITY_POSE, qpos_in_object_frame


def _object_folder(
    object_id: str, objects_dir: Path | None, folders: Mapping[str, str | os.PathLike[str]]
) -> Path:
    if object_id in folders:
        path = Path(folders[object_id])
    elif objects_dir is not None:
        path = objects_dir / object_id
    else:
        raise DatasetError(
            f"no object folder known for {object_id!r}", "pass --objects OBJECTS_DIR (the prepared objects)"
        )
    path = path.resolve()
    if not (path / "urdf" / "meshes").is_dir():
        raise DatasetError(
            f"{path} is not a prepared object folder (no urdf/meshes)",
            "pass the folder `dexonomy objects prepare` wrote",
        )
    return path


def _hand_convention(ds: RunDataset, hand: str | None) -> tuple[str, RootConvention]:
    """The run's hand, loaded: its joints must be the records' joints; its root frame converts."""
    from dexonomy_core.errors import DexonomyError
    from dexonomy_core.hand import load_hand

    name = hand or ds.hand
    if not name:
        raise DatasetError(
            "the run does not say which hand made it", "pass the hand (--hand NAME) to export it"
        )
    try:
        loaded = load_hand(name)
    except DexonomyError as exc:
        raise DatasetError(
            f"hand {name!r} cannot be loaded, and the export needs its root frame and joints: {exc.what}",
            exc.fix,
        ) from None
    if ds.joint_names and tuple(loaded.joint_names) != tuple(ds.joint_names):
        raise DatasetError(
            f"the run's joints {list(ds.joint_names)[:3]}... are not hand {name}'s MuJoCo joints"
            f" {list(loaded.joint_names)[:3]}...",
            "re-run with the same hand description",
        )
    return loaded.name, RootConvention.of_hand(loaded)


#: In the export root while an export runs; a killed export is redone without --overwrite.
IN_PROGRESS = ".export-in-progress"


def export_dexgraspbench(
    run: str | os.PathLike[str] | RunDataset,
    out_dir: str | os.PathLike[str],
    *,
    objects_dir: str | os.PathLike[str] | None = None,
    object_folders: Mapping[str, str | os.PathLike[str]] | None = None,
    successes_only: bool = True,
    overwrite: bool = False,
    hand: str | None = None,
) -> ExportReport:
    """Export a run's grasps as DexGraspBench files.

    Args:
        run: the run folder or its :class:`~dexonomy_core.dataset.RunDataset`.
        out_dir: the export root (``graspdata/`` is created in it).
        objects_dir: the prepared objects folder (``<objects_dir>/<object_id>``); default the
            run meta's ``objects_dir``.
        object_folders: object id -> folder, overriding ``objects_dir``.
        successes_only: export only successful grasps (default); otherwise every grasp that
            has all three poses.
        overwrite: replace ``.npy`` files already in the target folders (else an error).
        hand: the hand (a registered name or a hand.yaml); default the run's.

    Returns:
        An :class:`ExportReport`; ``<out>/export.json`` holds the same.

    Raises:
        DatasetError: no object folder, a target folder already holds files, the hand does
            not load, its joints are not the run's.
    """
    ds = run if isinstance(run, RunDataset) else load_run(run)
    out = Path(out_dir).resolve()
    if objects_dir is None and ds.meta.get("objects_dir"):
        objects_dir = ds.meta["objects_dir"]
    objects_path = Path(objects_dir) if objects_dir is not None else None
    folders = dict(object_folders or {})
    hand_name, convention = _hand_convention(ds, hand)
    cols = ds.columns
    have_poses = cols["pregrasp.present"] & cols["grasp.present"] & cols["squeeze.present"]
    chosen = cols["success"] & have_poses if successes_only else have_poses
    report = ExportReport(out)
    ids = cols["id"]
    for i in np.flatnonzero(~chosen):
        report.skipped[str(ids[i])] = (
            "not a success" if successes_only and not cols["success"][i] else "lacks a pose"
        )
    resolved: dict[str, Path] = {}
    counters: dict[Path, int] = {}
    marker = out / IN_PROGRESS
    resuming = _mark_in_progress(out, ds, int(chosen.sum()))
    for i in np.flatnonzero(chosen):
        oid = str(cols["object_id"][i])
        if oid not in resolved:
            resolved[oid] = _object_folder(oid, objects_path, folders)
        scale = float(cols["object_scale"][i])
        folder = out / "graspdata" / oid / config_dirname(scale)
        if folder not in counters:
            _empty_folder(folder, marker, may_replace=overwrite or resuming)
            counters[folder] = 0
        data = {"obj_path": str(resolved[oid]), "obj_scale": scale, "obj_pose": IDENTITY_POSE.copy()}
        for label in POSE_LABELS:
            qpos = np.concatenate([cols[f"{label}.root_pose"][i], cols[f"{label}.qpos"][i]])
            data[f"{label}_qpos"] = convention.to_file(qpos_in_object_frame(cols["T_world_obj"][i], qpos))
        path = folder / f"{counters[folder]}.npy"
        _save_atomic(path, data, out, left=int(chosen.sum()) - len(report.files))
        counters[folder] += 1
        report.files.append(path)
        report.ids.append(str(ids[i]))
    info = {
        **report.to_dict(),
        "run": str(ds.folder.parent),
        "hand": hand_name,
        "joint_names": list(ds.joint_names),
        "format": f"{FORMAT} graspdata (docs/protocol.md), checked against DexGraspBench {DEXGRASPBENCH_COMMIT}",
        "root_frame": {
            "T_frame_root": convention.T_frame_root.tolist(),
            "meaning": "each *_qpos[:7] is the pose of the hand file's world frame; the root body sits at T_frame_root in it",
        },
    }
    tmp = out / "export.json.tmp"
    try:
        tmp.write_text(json.dumps(info, indent=1) + "\n")
        os.replace(tmp, out / "export.json")
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        if is_disk_full(exc):
            raise disk_full_error(out, 65536) from None
        raise
    marker.unlink()
    return report


def _mark_in_progress(out: Path, ds: RunDataset, files: int) -> bool:
    """Leave the marker an export killed before its end leaves (the same export again then
    replaces its files); True if one was there already (whatever it names: that export's files
    are unfinished too)."""
    marker = out / IN_PROGRESS
    resuming = marker.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / f"{IN_PROGRESS}.tmp").write_text(str(ds.folder.resolve()) + "\n")
        os.replace(out / f"{IN_PROGRESS}.tmp", marker)
    except OSError as exc:
        if is_disk_full(exc):
            raise disk_full_error(out, files * 2048) from None
        raise
    return resuming


def _empty_folder(folder: Path, marker: Path, *, may_replace: bool) -> None:
    """Make a target folder and empty it of grasp files (refused unless ``may_replace``)."""
    folder.mkdir(parents=True, exist_ok=True)
    for stale in folder.glob(".tmp-*.npy"):
        stale.unlink()
    old = sorted(folder.glob("*.npy"))
    if old and not may_replace:
        marker.unlink()  # this refused export wrote nothing: it leaves no marker
        raise DatasetError(
            f"{folder} already holds {len(old)} grasp files", "pass --overwrite or another --out"
        )
    for p in old:
        p.unlink()


def _save_atomic(path: Path, data: dict[str, Any], out: Path, *, left: int) -> None:
    """Write one grasp file whole or not at all (``left``: files still to write, for the
    disk-full message)."""
    tmp = path.with_name(f".tmp-{path.name}")
    try:
        np.save(tmp, np.array(data, dtype=object), allow_pickle=True)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        if is_disk_full(exc):
            raise disk_full_error(out, left * 2048) from None  # a grasp file is about 1.5 kB
        raise
