"""The on-disk layout of a prepared object, and its reader.

``OBJECTS_DIR/<id>/`` is the layout of the authors' MeshProcess tool (docs/protocol.md "Object
folder"), so it is DexGraspBench-ready as it stands, plus files of our own::

    info/simplified.json        {"mass", "density", "scale", "gravity_center", "obb"} at density 1, scale 1
    info/prepared.json          ours: source hash, transform, repairs, mass properties, quality, tools, params
    mesh/normalized.obj         the cleaned source, normalised (AABB centred at 0, diagonal 2)
    mesh/simplified.obj         the query surface: one closed outward shell, ~2000 vertices
    mesh/coacd.obj              every convex piece in one file
    urdf/meshes/convex_piece_<k>.obj   the convex pieces, normalised frame
    urdf/coacd.urdf             one link, the pieces as collision and visual meshes
    mjcf/object.xml             one free body, the pieces as mesh geoms (scale 1, density 1)

A folder appears only complete: it is written under ``OBJECTS_DIR/.tmp/`` and renamed into
place (:func:`publish`). Every length is in normalised units; multiply by the object scale
``s`` to get metres (the object's diagonal is ``2 s`` metres).
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np

from dexonomy_core.errors import ObjectError

INFO_SIMPLIFIED = "info/simplified.json"
INFO_PREPARED = "info/prepared.json"
MESH_NORMALIZED = "mesh/normalized.obj"
MESH_SIMPLIFIED = "mesh/simplified.obj"
MESH_COACD = "mesh/coacd.obj"
PIECES_DIR = "urdf/meshes"
PIECE_PATTERN = "convex_piece_{k}.obj"
URDF = "urdf/coacd.urdf"
MJCF = "mjcf/object.xml"
TMP_DIR = ".tmp"
FAILURES = "failures.jsonl"
SCHEMA_VERSION = 1

REQUIRED_FILES = (INFO_SIMPLIFIED, INFO_PREPARED, MESH_SIMPLIFIED, MJCF)


def piece_path(k: int) -> str:
    """Relative path of convex piece ``k`` inside an object folder."""
    return f"{PIECES_DIR}/{PIECE_PATTERN.format(k=k)}"


def new_tmp_dir(objects_dir: Path, object_id: str) -> Path:
    """A fresh private folder under ``OBJECTS_DIR/.tmp/`` to write one object into."""
    path = objects_dir / TMP_DIR / f"{object_id}.{os.getpid()}.{uuid.uuid4().hex[:8]}"
    path.mkdir(parents=True)
    return path


def publish(tmp: Path, final: Path) -> None:
    """Move a completely written object folder into place, replacing an older one.

    Both renames are atomic on one file system; a reader sees the old folder, no folder or the
    new one, never half of one.
    """
    trash = None
    if final.exists():
        trash = tmp.parent / f"trash.{final.name}.{uuid.uuid4().hex[:8]}"
        os.replace(final, trash)
    os.replace(tmp, final)
    if trash is not None:
        shutil.rmtree(trash, ignore_errors=True)


def clean_stale_tmp(objects_dir: Path) -> int:
    """Remove what killed runs left under ``OBJECTS_DIR/.tmp/`` (only folders of dead processes).

    Returns:
        How many folders were removed.
    """
    root = objects_dir / TMP_DIR
    if not root.is_dir():
        return 0
    removed = 0
    for child in root.iterdir():
        parts = child.name.split(".")
        pid = int(parts[-2]) if len(parts) >= 3 and parts[-2].isdigit() else None
        if pid is not None and pid != os.getpid() and _pid_alive(pid):
            continue
        shutil.rmtree(child, ignore_errors=True)
        removed += 1
    with contextlib.suppress(OSError):  # another process may still be writing there
        root.rmdir()  # gone once empty: a finished batch leaves no .tmp/ behind
    return removed


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def write_json(path: Path, data: Any) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")


def mjcf_xml(
    object_id: str,
    pieces: list[str],
    mass_properties: dict[str, Any],
    *,
    scale: float = 1.0,
    mass: float | None = None,
    density: float = 1.0,
    meshdir: str | None = None,
    free_joint: bool = True,
) -> str:
    """An MJCF model with the object as one body: the convex pieces as mesh geoms.

    Args:
        object_id: names the body (``<id>``), its joint (``<id>_free``), meshes and geoms.
        pieces: piece OBJ files, relative to ``meshdir`` (or absolute).
        mass_properties: ``volume``, ``center_of_mass`` (3,), ``inertia`` (3, 3) at density 1 and
            scale 1 (normalised units), as in ``info/prepared.json``.
        scale: object scale s (metres per normalised unit).
        mass: body mass in kg; if None, ``density * volume * s**3``.
        density: used when ``mass`` is None, kg per cubic metre.
        meshdir: the compiler's mesh folder (relative to the model file, or absolute).
        free_joint: give the body a free joint (else it is welded to the world).

    Returns:
        The XML text of a complete ``<mujoco>`` model.
    """
    volume = float(mass_properties["volume"])
    com = np.asarray(mass_properties["center_of_mass"], dtype=np.float64) * scale
    inertia_unit = np.asarray(mass_properties["inertia"], dtype=np.float64)
    rho = density if mass is None else mass / (volume * scale**3)
    body_mass = rho * volume * scale**3
    inertia = rho * inertia_unit * scale**5
    full = [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]]
    name = quoteattr(object_id)[1:-1]
    meshdir_attr = f" meshdir={quoteattr(meshdir)}" if meshdir else ""
    lines = [
        f'<mujoco model="{name}">',
        f'  <compiler angle="radian"{meshdir_attr}/>',
        "  <asset>",
    ]
    for k, piece in enumerate(pieces):
        lines.append(
            f'    <mesh name="{name}_piece_{k}" file={quoteattr(piece)} scale="{scale:.9g} {scale:.9g} {scale:.9g}"/>'
        )
    lines += [
        "  </asset>",
        "  <worldbody>",
        f'    <body name="{name}">',
    ]
    if free_joint:
        lines.append(f'      <freejoint name="{name}_free"/>')
    lines.append(
        f'      <inertial pos="{com[0]:.9g} {com[1]:.9g} {com[2]:.9g}" mass="{body_mass:.9g}" fullinertia="'
        + " ".join(f"{x:.9g}" for x in full)
        + '"/>'
    )
    for k in range(len(pieces)):
        lines.append(f'      <geom name="{name}_piece_{k}" type="mesh" mesh="{name}_piece_{k}"/>')
    lines += ["    </body>", "  </worldbody>", "</mujoco>", ""]
    return "\n".join(lines)


def urdf_xml(object_id: str, pieces: list[str], mass_properties: dict[str, Any]) -> str:
    """A URDF with one link: the pieces as visual and collision meshes, inertia at density 1."""
    com = mass_properties["center_of_mass"]
    inertia = np.asarray(mass_properties["inertia"])
    name = quoteattr(object_id)[1:-1]
    lines = [
        f'<robot name="{name}">',
        f'  <link name="{name}">',
        "    <inertial>",
        f'      <origin xyz="{com[0]:.9g} {com[1]:.9g} {com[2]:.9g}"/>',
        f'      <mass value="{mass_properties["mass"]:.9g}"/>',
        f'      <inertia ixx="{inertia[0, 0]:.9g}" ixy="{inertia[0, 1]:.9g}" ixz="{inertia[0, 2]:.9g}" '
        f'iyy="{inertia[1, 1]:.9g}" iyz="{inertia[1, 2]:.9g}" izz="{inertia[2, 2]:.9g}"/>',
        "    </inertial>",
    ]
    for piece in pieces:
        for tag in ("visual", "collision"):
            lines += [
                f"    <{tag}>",
                f"      <geometry><mesh filename={quoteattr(piece)}/></geometry>",
                f"    </{tag}>",
            ]
    lines += ["  </link>", "</robot>", ""]
    return "\n".join(lines)


@dataclass(frozen=True)
class PreparedObjectFolder:
    """A prepared object read back from its folder (maps onto the records' ``PreparedObject``).

    Attributes:
        id: the folder's name.
        path: the folder.
        info: ``info/prepared.json``.
        simplified: ``info/simplified.json``.
    """

    id: str
    path: Path
    info: dict[str, Any]
    simplified: dict[str, Any]

    @property
    def query_surface_path(self) -> Path:
        return self.path / MESH_SIMPLIFIED

    @property
    def piece_paths(self) -> list[Path]:
        return [self.path / piece_path(k) for k in range(int(self.info["decomposition"]["pieces"]))]

    @property
    def mass_properties(self) -> dict[str, Any]:
        """``volume``, ``mass``, ``density``, ``center_of_mass`` (3,), ``inertia`` (3, 3): density 1, scale 1."""
        return dict(self.info["mass_properties"])

    @property
    def volume(self) -> float:
        """Enclosed volume of the query surface, normalised units cubed."""
        return float(self.info["mass_properties"]["volume"])

    def query_surface(self) -> tuple[np.ndarray, np.ndarray]:
        """``(vertices (N, 3) float64, faces (M, 3) int64)`` of ``mesh/simplified.obj``, normalised frame."""
        from dexonomy_core.objects.mesh_io import read_obj

        return read_obj(self.query_surface_path)

    def convex_pieces(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Each convex piece as ``(vertices, faces)``, normalised frame."""
        from dexonomy_core.objects.mesh_io import read_obj

        return [read_obj(p) for p in self.piece_paths]

    def mjcf(
        self, scale: float = 1.0, mass: float | None = None, density: float = 1.0, free_joint: bool = True
    ) -> str:
        """MJCF text of this object as one body at ``scale`` (absolute mesh paths; see :func:`mjcf_xml`)."""
        return mjcf_xml(
            self.id,
            [str(p) for p in self.piece_paths],
            self.mass_properties,
            scale=scale,
            mass=mass,
            density=density,
            free_joint=free_joint,
        )

    def warp_mesh(self, scale: float = 1.0, device: str = "cpu") -> Any:
        """The query surface as a ``warp.Mesh`` (metres at ``scale``), with winding-number support.

        The returned mesh keeps its ``points`` and ``indices`` arrays alive.
        """
        from dexonomy_core.objects.winding import _warp

        wp = _warp()
        vertices, faces = self.query_surface()
        points = wp.array(
            np.ascontiguousarray(vertices * scale, dtype=np.float32), dtype=wp.vec3, device=device
        )
        indices = wp.array(
            np.ascontiguousarray(faces, dtype=np.int32).reshape(-1), dtype=wp.int32, device=device
        )
        return wp.Mesh(points=points, indices=indices, support_winding_number=True)


def load_prepared_object(path: str | os.PathLike[str]) -> PreparedObjectFolder:
    """Read a prepared object folder.

    Raises:
        ObjectError: the folder is missing, incomplete or of another schema version.
    """
    path = Path(path)
    if not path.is_dir():
        raise ObjectError(f"{path}: no such object folder", "run `dexonomy objects prepare` first")
    missing = [name for name in REQUIRED_FILES if not (path / name).is_file()]
    if missing:
        raise ObjectError(
            f"{path}: not a prepared object (missing {', '.join(missing)})", "prepare it again with --force"
        )
    info = json.loads((path / INFO_PREPARED).read_text())
    if info.get("schema_version") != SCHEMA_VERSION:
        raise ObjectError(
            f"{path}: object folder schema {info.get('schema_version')!r}, this version reads {SCHEMA_VERSION}",
            "prepare it again with --force",
        )
    simplified = json.loads((path / INFO_SIMPLIFIED).read_text())
    for k in range(int(info["decomposition"]["pieces"])):
        if not (path / piece_path(k)).is_file():
            raise ObjectError(f"{path}: convex piece {k} is missing", "prepare it again with --force")
    return PreparedObjectFolder(id=path.name, path=path, info=info, simplified=simplified)


def list_prepared_objects(objects_dir: str | os.PathLike[str]) -> list[PreparedObjectFolder]:
    """Every complete object folder directly under ``objects_dir``, sorted by id."""
    root = Path(objects_dir)
    found: list[PreparedObjectFolder] = []
    if not root.is_dir():
        return found
    for child in sorted(root.iterdir()):
        if child.is_dir() and not child.name.startswith(".") and (child / INFO_PREPARED).is_file():
            try:
                found.append(load_prepared_object(child))
            except (ObjectError, ValueError, KeyError):
                continue
    return found


def read_failures(objects_dir: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The records of ``OBJECTS_DIR/failures.jsonl`` (one dict per failed source)."""
    path = Path(objects_dir) / FAILURES
    if not path.is_file():
        return []
    records = []
    for line in path.read_text().splitlines():
        line = line.strip()
        if line:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return records


def prepare_hint(objects_dir: Path) -> str:
    """What to run when ``objects_dir`` holds no prepared object: prepare the raw meshes it holds
    into another folder, or some meshes into it."""
    from dexonomy_core.objects.mesh_io import MESH_SUFFIXES

    raw = objects_dir.is_dir() and any(
        p.suffix.lower().lstrip(".") in MESH_SUFFIXES for p in objects_dir.rglob("*") if p.is_file()
    )
    if raw:
        prepared = objects_dir.with_name(objects_dir.name + "_prepared")
        return (
            f"it holds raw meshes: prepare them first, `dexonomy objects prepare {objects_dir} --out {prepared}`, "
            f"then pass --objects {prepared}"
        )
    return f"run `dexonomy objects prepare MESHES... --out {objects_dir}` first"


def prepared_object_records(objects_dir: str | os.PathLike[str], only: str | None = None) -> list[Any]:
    """The prepared objects of a folder as :class:`~dexonomy_core.records.PreparedObject` records.

    Args:
        objects_dir: folder of prepared objects.
        only: comma-separated object ids to keep (default: all).

    Raises:
        ObjectError: an id of ``only`` is not prepared there, or the folder holds none.
    """
    from dexonomy_core.records import PreparedObject

    found = list_prepared_objects(objects_dir)
    if not found:
        what = "holds no prepared object" if Path(objects_dir).is_dir() else "is no folder"
        raise ObjectError(f"{objects_dir} {what}", prepare_hint(Path(objects_dir)))
    if only:
        wanted = {x.strip() for x in only.split(",") if x.strip()}
        missing = wanted - {o.id for o in found}
        if missing:
            raise ObjectError(
                f"no prepared object {', '.join(sorted(missing))} in {objects_dir}",
                f"prepared: {', '.join(o.id for o in found)}",
            )
        found = [o for o in found if o.id in wanted]
    return [
        PreparedObject(
            id=o.id,
            folder=str(Path(o.path).resolve()),
            query_mesh="mesh/simplified.obj",
            convex_pieces=tuple(str(Path(p).relative_to(o.path)) for p in o.piece_paths),
        )
        for o in found
    ]
