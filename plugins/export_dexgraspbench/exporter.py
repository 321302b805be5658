"""Write a run's grasps in the DexGraspBench format (docs/protocol.md "Export").

Layout: ``<out>/graspdata/<object_id>/<config>/<i>.npy``, one file per grasp, each
``np.save(path, dict)`` with exactly the keys of :data:`KEYS`:

=================  ========================  ======================================================
``obj_path``       str                       absolute path of the prepared object folder
``obj_scale``      float                     metres per normalised unit
``obj_pose``       (7,) float64              object position (m) + quaternion w,x,y,z in the world:
                                             always the identity (below)
``pregrasp_qpos``  (7 + n,) float64          hand root pose (world pose of the root body's frame,
``grasp_qpos``                               m + quat wxyz) then the n joints in MuJoCo order
``squeeze_qpos``
=================  ========================  ======================================================

The grasps are written in the object's frame (the object at the origin in its own orientation,
the hand around it), the frame our validator uses
(:meth:`dexonomy_plugins.validate_mujoco.batch.ValidationJob.in_object_frame`): DexGraspBench
pushes along the world axes, so it then pushes every grasp the way ours did.

``<config>`` is ``scale011`` for scale 0.11 (hundredths, three digits); a scale that is not a
whole number of hundredths is written ``scale_0.0850`` (four decimals). ``i`` counts 0, 1, ...
per folder in dataset order. ``<out>/export.json`` maps each file back to its grasp id.

The dataset stores these quantities in its own world (``T_world_obj``, each pose's
``root_pose`` and ``qpos`` in ``joint_names`` = MuJoCo order); the export moves the root poses
into the object's frame and copies the joints; when the hand can be loaded the joint order is
checked against the MuJoCo model's.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.dataset import DatasetError, RunDataset, load_run
from dexonomy_core.records.poses import IDENTITY_POSE, qpos_in_object_frame

KEYS = ("obj_path", "obj_scale", "obj_pose", "pregrasp_qpos", "grasp_qpos", "squeeze_qpos")
"""The keys of every exported file, exactly."""


@dataclass
class ExportReport:
    """What an export wrote.

    Attributes:
        out_dir: the export root.
        files: the files written, in dataset order.
        ids: the grasp id of each file.
        skipped: grasps not exported, id -> reason (e.g. not a success, no pose).
    """

    out_dir: Path
    files: list[Path] = field(default_factory=list)
    ids: list[str] = field(default_factory=list)
    skipped: dict[str, str] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {
            "out_dir": str(self.out_dir),
            "count": len(self.files),
            "files": {str(p.relative_to(self.out_dir)): i for p, i in zip(self.files, self.ids, strict=True)},
            "skipped": dict(self.skipped),
        }


def config_dirname(scale: float) -> str:
    """``scale011`` for 0.11; ``scale_0.0850`` for a scale that is not whole hundredths."""
    hundredths = scale * 100.0
    if abs(hundredths - round(hundredths)) < 1e-6:
        return f"scale{round(hundredths):03d}"
    return f"scale_{scale:.4f}"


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


def _check_joint_order(ds: RunDataset) -> None:
    """The records' joints must be the hand's MuJoCo joints, in MuJoCo order (when the hand loads)."""
    if not ds.hand or not ds.joint_names:
        return
    from dexonomy_core.errors import DexonomyError

    try:
        from dexonomy_core.hand import load_hand

        hand = load_hand(ds.hand)
    except DexonomyError:
        return  # an unregistered hand: trust the records
    if tuple(hand.joint_names) != tuple(ds.joint_names):
        raise DatasetError(
            f"the run's joints {list(ds.joint_names)[:3]}... are not hand {ds.hand}'s MuJoCo joints {list(hand.joint_names)[:3]}...",
            "re-run with the same hand description",
        )


def export_dexgraspbench(
    run: str | os.PathLike[str] | RunDataset,
    out_dir: str | os.PathLike[str],
    *,
    objects_dir: str | os.PathLike[str] | None = None,
    object_folders: Mapping[str, str | os.PathLike[str]] | None = None,
    successes_only: bool = True,
    overwrite: bool = False,
    check_joint_order: bool = True,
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
        check_joint_order: compare the joints with the hand's MuJoCo model when it loads.

    Returns:
        An :class:`ExportReport`; ``<out>/export.json`` holds the same.

    Raises:
        DatasetError: no object folder, a target folder already holds files, wrong joints.
    """
    ds = run if isinstance(run, RunDataset) else load_run(run)
    out = Path(out_dir).resolve()
    if objects_dir is None and ds.meta.get("objects_dir"):
        objects_dir = ds.meta["objects_dir"]
    objects_path = Path(objects_dir) if objects_dir is not None else None
    folders = dict(object_folders or {})
    if check_joint_order:
        _check_joint_order(ds)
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
    for i in np.flatnonzero(chosen):
        oid = str(cols["object_id"][i])
        if oid not in resolved:
            resolved[oid] = _object_folder(oid, objects_path, folders)
        scale = float(cols["object_scale"][i])
        folder = out / "graspdata" / oid / config_dirname(scale)
        if folder not in counters:
            folder.mkdir(parents=True, exist_ok=True)
            old = sorted(folder.glob("*.npy"))
            if old and not overwrite:
                raise DatasetError(
                    f"{folder} already holds {len(old)} grasp files", "pass --overwrite or another --out"
                )
            for p in old:
                p.unlink()
            counters[folder] = 0
        data = {
            "obj_path": str(resolved[oid]),
            "obj_scale": scale,
            "obj_pose": IDENTITY_POSE.copy(),
            **{
                f"{label}_qpos": qpos_in_object_frame(
                    cols["T_world_obj"][i],
                    np.concatenate([cols[f"{label}.root_pose"][i], cols[f"{label}.qpos"][i]]),
                )
                for label in ("pregrasp", "grasp", "squeeze")
            },
        }
        assert tuple(data) == KEYS
        path = folder / f"{counters[folder]}.npy"
        tmp = folder / f".tmp-{counters[folder]}.npy"
        np.save(tmp, np.array(data, dtype=object), allow_pickle=True)
        os.replace(tmp, path)
        counters[folder] += 1
        report.files.append(path)
        report.ids.append(str(ids[i]))
    info = {
        **report.to_dict(),
        "run": str(ds.folder.parent),
        "hand": ds.hand,
        "joint_names": list(ds.joint_names),
        "format": "DexGraspBench graspdata (docs/protocol.md)",
    }
    out.mkdir(parents=True, exist_ok=True)
    (out / "export.json").write_text(json.dumps(info, indent=1) + "\n")
    return report
