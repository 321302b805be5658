"""Read DexGraspBench grasp files (the format: :mod:`.format`) into records our validator judges.

:func:`read_grasp_file` returns the file's numbers as they are (the root frame's pose);
:class:`DexGraspBenchReader` (registered as the grasp reader ``dexgraspbench``) moves them to
the hand's root body through its :class:`~.format.RootConvention`. Pickle files run code when
loaded: validate only files you trust. Judging such files is
:func:`dexonomy_core.validation.validate` (``dexonomy validate FILES --hand H``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from dexonomy_plugins.dexgraspbench import FORCE_FRAME
from dexonomy_plugins.dexgraspbench.format import KEYS, RootConvention

from dexonomy_core.errors import ConfigError, DexonomyError, ObjectError
from dexonomy_core.records.grasp import HandPose, RefinedGrasp
from dexonomy_core.validation import ReadGrasp


class GraspFileError(DexonomyError):
    """A DexGraspBench grasp file is unreadable or lacks a key."""


@dataclass(frozen=True)
class DexGraspBenchGrasp:
    """One grasp read from a DexGraspBench file.

    Attributes:
        path: the file.
        obj_path: the object folder (resolved: a file inside the folder is accepted).
        obj_scale: metres per normalised unit.
        obj_pose: (7,) float64, object pose in the world (m, quat w,x,y,z).
        pregrasp_qpos, grasp_qpos, squeeze_qpos: (7 + n,) float64 each, as in the file: the
            DexGraspBench root frame's pose, then the joints.
    """

    path: Path
    obj_path: Path
    obj_scale: float
    obj_pose: np.ndarray
    pregrasp_qpos: np.ndarray
    grasp_qpos: np.ndarray
    squeeze_qpos: np.ndarray


def _object_folder(obj_path: str, grasp_file: Path) -> Path:
    """The object folder for ``obj_path`` (a folder, or a file somewhere inside one). A relative
    path is taken from the working directory, else from the nearest folder above the grasp
    file that holds it (DexGraspBench's own files are relative to its checkout)."""
    p = Path(obj_path)
    if not p.is_absolute() and not p.exists():
        for base in grasp_file.resolve().parents:
            if (base / p).exists():
                p = base / p
                break
    for cand in [p, *p.parents] if p.suffix else [p]:
        if (cand / "urdf" / "meshes").is_dir():
            return cand
    return p


def read_grasp_file(path: str | Path) -> DexGraspBenchGrasp:
    """Read one DexGraspBench grasp file.

    Raises:
        GraspFileError: unreadable, not a dict, a key missing, or a vector of the wrong shape.
    """
    path = Path(path)
    try:
        raw = np.load(path, allow_pickle=True)
        data = raw.item() if isinstance(raw, np.ndarray) and raw.dtype == object and raw.shape == () else raw
    except Exception as exc:  # a corrupt file must not stop a batch
        raise GraspFileError(
            f"{path}: cannot be read as a DexGraspBench grasp ({exc})", "re-export it"
        ) from None
    if not isinstance(data, dict):
        raise GraspFileError(f"{path}: holds a {type(data).__name__}, not a dict", "save a dict with np.save")
    missing = [k for k in KEYS if k not in data]
    if missing:
        raise GraspFileError(
            f"{path}: missing keys {missing}", f"a DexGraspBench grasp has {', '.join(KEYS)}"
        )
    vecs = {}
    for key in ("obj_pose", "pregrasp_qpos", "grasp_qpos", "squeeze_qpos"):
        v = np.asarray(data[key], dtype=np.float64).reshape(-1)
        if not np.isfinite(v).all():
            raise GraspFileError(f"{path}: {key} has non-finite values", "re-export it")
        vecs[key] = v
    if vecs["obj_pose"].shape != (7,):
        raise GraspFileError(
            f"{path}: obj_pose has {vecs['obj_pose'].size} values, expected 7", "position + quat wxyz"
        )
    n = {vecs[k].size for k in ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos")}
    if len(n) != 1 or min(n) < 8:
        raise GraspFileError(
            f"{path}: the three hand vectors have lengths {sorted(n)}", "give 7 + n values each"
        )
    return DexGraspBenchGrasp(
        path=path,
        obj_path=_object_folder(str(data["obj_path"]), path),
        obj_scale=float(data["obj_scale"]),
        **vecs,
    )


def find_grasp_files(paths: str | Path | Iterable[str | Path]) -> list[Path]:
    """Every ``*.npy`` file under the given files / folders, sorted, without duplicates."""
    items = [paths] if isinstance(paths, (str, Path)) else list(paths)
    found: set[Path] = set()
    for item in items:
        p = Path(item)
        if p.is_dir():
            found.update(x for x in p.rglob("*.npy") if x.is_file())
        elif p.is_file():
            found.add(p)
        else:
            raise ConfigError(f"{p} does not exist", "pass grasp files or folders that hold them")
    return sorted(found)


class DexGraspBenchReader:
    """The DexGraspBench format as a grasp reader of :func:`dexonomy_core.validation.validate`
    (registered as ``dexgraspbench``). The six forces follow the file's world axes, as
    DexGraspBench applies them (files of ``dexonomy export`` are in the object's frame)."""

    force_frame = FORCE_FRAME

    def claims(self, paths: Sequence[Path]) -> bool:
        """Files ending in ``.npy``, or folders (searched for them)."""
        return all(p.is_dir() or p.suffix == ".npy" for p in paths)

    def read(self, paths: Sequence[Path], hand: str) -> list[ReadGrasp]:
        from dexonomy_core.hand import load_hand

        loaded = load_hand(hand)
        joint_names = tuple(loaded.joint_names)
        convention = RootConvention.of_hand(loaded)
        grasp_id = _id_namer(paths)
        entries = []
        for f in find_grasp_files(paths):
            try:
                g = _checked(f, hand, len(joint_names))
            except DexonomyError as exc:
                entries.append(ReadGrasp(f, grasp_id(f), error=str(exc)))
                continue
            record = RefinedGrasp(
                id=grasp_id(f),
                hand=hand,
                object_id=g.obj_path.name,
                object_scale=g.obj_scale,
                template="",
                grasp_type="",
                T_world_obj=g.obj_pose,
                joint_names=joint_names,
                pregrasp=HandPose.from_qpos(convention.from_file(g.pregrasp_qpos)),
                grasp=HandPose.from_qpos(convention.from_file(g.grasp_qpos)),
                squeeze=HandPose.from_qpos(convention.from_file(g.squeeze_qpos)),
            )
            entries.append(ReadGrasp(f, record.id, record, g.obj_path.parent))
        return entries


def _id_namer(paths: str | Path | Iterable[str | Path]) -> Callable[[Path], str]:
    """A grasp's id: its path below the folder given, without suffix; files given one by one:
    their path below the deepest folder they share (one file: its stem), so ids stay unique."""
    import os

    roots = [Path(p) for p in ([paths] if isinstance(paths, (str, Path)) else paths)]
    loose = [r.resolve().parent for r in roots if not r.is_dir()]
    shared = Path(os.path.commonpath(loose)) if loose else None

    def grasp_id(path: Path) -> str:
        for r in roots:
            if r.is_dir() and path.is_relative_to(r):
                return path.relative_to(r).with_suffix("").as_posix()
        full = path.resolve()
        if shared is not None and full.is_relative_to(shared):
            return full.relative_to(shared).with_suffix("").as_posix()
        return path.with_suffix("").name

    return grasp_id


def _checked(path: Path, hand: str, n_joints: int) -> DexGraspBenchGrasp:
    """Read one file and check it fits the hand and names a prepared object."""
    g = read_grasp_file(path)
    if g.grasp_qpos.size != 7 + n_joints:
        raise GraspFileError(
            f"{path}: hand vectors have {g.grasp_qpos.size} values but {hand} needs {7 + n_joints}",
            "pass the hand the grasps were made for (--hand)",
        )
    if not (g.obj_path / "urdf" / "meshes").is_dir():
        raise ObjectError(f"{path}: object folder {g.obj_path} has no urdf/meshes", "prepare the object")
    return g
