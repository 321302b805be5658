"""Prepare one object: load, repair, normalise, remesh, decompose, write the folder.

``prepare_object`` is the whole pipeline for one source file; :mod:`dexonomy_core.objects.batch`
runs it over many files in parallel processes with the cache and the failure log.
"""

from __future__ import annotations

import hashlib
import re
import resource
import shutil
import time
from dataclasses import asdict, dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.errors import ObjectError
from dexonomy_core.objects import folder as layout
from dexonomy_core.objects.repair import Repair, guess_units

#: File stems that say nothing about the object: the id comes from the parent folder instead.
GENERIC_STEMS = frozenset(
    {"textured", "model", "mesh", "nontextured", "scene", "object", "untitled", "model_normalized"}
)

#: Bump when the output of the same parameters changes (it invalidates every cache entry).
PIPELINE_VERSION = 1

#: Repairs past these change the object's shape: the object is refused unless ``accept_repairs``.
#: (Prepared YCB scans: volume within 3 %, nothing invented, no NaN; docs/bench/objects_ycb.json.)
MAX_REPAIR_VOLUME_CHANGE = 0.10
"""Relative change of the enclosed volume (query surface vs the source's winding-number volume)."""
MAX_REPAIR_INVENTED_FRACTION = 0.05
"""Share of the query surface that had to be invented to close holes."""
MAX_REPAIR_DROPPED_VERTICES = 0.001
"""Share of the source's vertices dropped for being NaN/inf (their triangles go with them)."""


@dataclass(frozen=True)
class PrepareParams:
    """Every parameter that shapes a prepared object (hashed into the cache key).

    Lengths are in normalised units (object AABB diagonal = 2).

    Attributes:
        target_vertices: query-surface decimation target (the paper's ACVD target is 2000).
        max_target_vertices: thin walls may double the target up to this.
        grid_h_max: coarsest marching-cubes grid step.
        grid_h_min: finest grid step (thin walls).
        cells_per_thickness: grid steps across the estimated wall thickness ``2 V / A``.
        max_grid_points: memory bound on the dense grid (raises the step if exceeded).
        max_refinements: grid refinements when the remesh loses volume.
        volume_tol: relative volume shortfall (remesh vs winding number) that triggers a refinement.
        simplify_volume_tol: relative volume change allowed by decimation.
        max_dropped_fraction: volume fraction of loose parts that may be dropped; more is refused.
        invented_distance: a query-surface point farther than this from the source is "invented"
            (a cap over a hole).
        max_invented_fraction: more invented surface than this is refused (an open sheet).
        volume_samples: Monte Carlo points for the winding-number volume.
        quality_samples: surface samples for the recorded fidelity.
        max_source_faces: larger sources are decimated to this many faces first (recorded).
        coacd_*: CoACD parameters (``threshold`` is its concavity bound).
        seed: every random choice (sampling, CoACD).
    """

    target_vertices: int = 2000
    max_target_vertices: int = 16000
    grid_h_max: float = 0.01
    grid_h_min: float = 0.004
    cells_per_thickness: float = 2.5
    max_grid_points: int = 40_000_000
    max_refinements: int = 2
    volume_tol: float = 0.03
    simplify_volume_tol: float = 0.02
    max_dropped_fraction: float = 0.05
    invented_distance: float = 0.05
    max_invented_fraction: float = 0.25
    volume_samples: int = 50_000
    quality_samples: int = 20_000
    max_source_faces: int = 1_500_000
    coacd_threshold: float = 0.05
    coacd_max_hulls: int = 32
    coacd_resolution: int = 2000
    coacd_mcts_nodes: int = 10
    coacd_mcts_iterations: int = 60
    coacd_mcts_max_depth: int = 3
    coacd_max_hull_vertices: int = 128
    seed: int = 0

    def to_json(self) -> dict[str, Any]:
        return {"pipeline_version": PIPELINE_VERSION, **asdict(self)}


def base_object_id(source: Path) -> str:
    """The id a source gets before clash resolution.

    The parent folder's name when the file name is generic (``textured.obj`` of a YCB scan,
    ``model.obj``, ``mesh.obj``), else the file stem; characters other than letters, digits,
    ``.``, ``_`` and ``-`` become ``_``.
    """
    stem = source.stem
    raw = (
        source.resolve().parent.name
        if stem.lower() in GENERIC_STEMS and source.resolve().parent.name
        else stem
    )
    clean = re.sub(r"[^A-Za-z0-9._-]+", "_", raw).strip("._") or "object"
    return clean


def clash_suffix(source: Path) -> str:
    """Short hash of the resolved source path, appended to an id that is already taken."""
    return hashlib.sha256(str(source.resolve()).encode()).hexdigest()[:8]


def tool_versions() -> dict[str, str]:
    """Versions of the packages whose behaviour shapes the output."""
    versions = {}
    for dist in (
        "dexonomy",
        "numpy",
        "trimesh",
        "manifold3d",
        "fast-simplification",
        "scikit-image",
        "warp-lang",
        "coacd",
        "scipy",
    ):
        try:
            versions[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            versions[dist] = "absent"
    return versions


def mass_properties(vertices: np.ndarray, faces: np.ndarray) -> dict[str, Any]:
    """Volume, mass, centre of mass and inertia (about the centre of mass, object axes) at density 1.

    Args:
        vertices: (N, 3) float64, normalised frame, a closed outward surface.
        faces: (M, 3) int64.

    Returns:
        ``{"density": 1.0, "volume", "mass", "center_of_mass": (3,), "inertia": (3, 3)}`` as lists.
    """
    import trimesh

    mesh = trimesh.Trimesh(vertices, faces, process=False, validate=False)
    props = mesh.mass_properties
    return {
        "density": 1.0,
        "volume": float(props.volume),
        "mass": float(props.mass),
        "center_of_mass": [float(x) for x in props.center_mass],
        "inertia": np.asarray(props.inertia, dtype=np.float64).tolist(),
    }


def oriented_box(vertices: np.ndarray) -> dict[str, Any]:
    """Minimum-volume oriented bounding box of points (normalised frame).

    Returns:
        ``center`` (3,), ``rotation`` (3, 3) whose columns are the box axes in the object frame,
        ``extents`` (3,) full side lengths, ``corners`` (8, 3).
    """
    import trimesh

    to_origin, extents = trimesh.bounds.oriented_bounds(np.asarray(vertices, dtype=np.float64))
    box_to_obj = np.linalg.inv(to_origin)
    signs = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    corners = (signs * extents) @ box_to_obj[:3, :3].T + box_to_obj[:3, 3]
    return {
        "center": box_to_obj[:3, 3].tolist(),
        "rotation": box_to_obj[:3, :3].tolist(),
        "extents": np.asarray(extents).tolist(),
        "corners": corners.tolist(),
    }


def shape_changes(repairs: list[Repair], quality: dict[str, float], vertices_in: int) -> list[str]:
    """The repairs that changed the shape past the thresholds above, one phrase each."""
    out = []
    nonfinite = sum(r.count for r in repairs if r.kind == "nonfinite_vertices")
    if vertices_in and nonfinite / vertices_in > MAX_REPAIR_DROPPED_VERTICES:
        out.append(
            f"{nonfinite} of {vertices_in} vertices were NaN/inf and were dropped with their triangles "
            "(the surface there is guessed)"
        )
    change = quality["volume_ratio"] - 1.0
    if abs(change) > MAX_REPAIR_VOLUME_CHANGE:
        why = " (thin walls were thickened)" if any(r.kind == "thickened" for r in repairs) else ""
        out.append(f"the volume changes by {change:+.0%}{why}")
    if quality["invented_fraction"] > MAX_REPAIR_INVENTED_FRACTION:
        out.append(f"{quality['invented_fraction']:.0%} of the surface was invented to close holes")
    return out


@dataclass
class _Normalised:
    """A source mesh repaired and normalised (AABB centre at the origin, diagonal 2)."""

    vertices: np.ndarray
    faces: np.ndarray
    repairs: list[Repair]
    source_stats: dict[str, Any]
    centre: np.ndarray
    scale: float
    diagonal: float
    units: str


def _load_and_normalise(source: Path, params: PrepareParams, timings: dict[str, float]) -> _Normalised:
    """Load, repair (decimating a huge source first), normalise; guess the file's units."""
    from dexonomy_core.objects.mesh_io import load_source_mesh
    from dexonomy_core.objects.repair import repair_mesh

    t0 = time.perf_counter()
    raw_vertices, raw_faces = load_source_mesh(source)
    timings["load"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    repaired = repair_mesh(raw_vertices, raw_faces, name=str(source))
    del raw_vertices, raw_faces
    repairs: list[Repair] = list(repaired.repairs)
    vertices, faces = repaired.vertices, repaired.faces
    if len(faces) > params.max_source_faces:
        import fast_simplification

        before = len(faces)
        vertices, faces = fast_simplification.simplify(
            vertices, faces, target_reduction=1.0 - params.max_source_faces / before
        )
        faces = np.asarray(faces, dtype=np.int64)
        repairs.append(
            Repair("predecimated", before, f"{before} triangles decimated to {len(faces)} before the remesh")
        )
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    centre = 0.5 * (lo + hi)
    diagonal = float(np.linalg.norm(hi - lo))
    scale = 2.0 / diagonal
    units = guess_units(diagonal)
    if units != "m":
        repairs.append(
            Repair(
                "units",
                0,
                f"AABB diagonal {diagonal:.4g} file units is {diagonal:.4g} m if read as metres: taken as millimetres "
                f"({diagonal / 1000:.4g} m); the prepared object is normalised, so only the record changes",
            )
        )
    timings["repair"] = time.perf_counter() - t0
    return _Normalised(
        (vertices - centre) * scale, faces, repairs, repaired.stats, centre, scale, diagonal, units
    )


def _write_meshes(
    tmp: Path,
    object_id: str,
    mesh: _Normalised,
    surface: Any,
    pieces: list[Any],
    props: dict[str, Any],
    obb: Any,
) -> None:
    """The object folder's meshes, URDF, MJCF and DexGraspBench info, into ``tmp``."""
    from dexonomy_core.objects.mesh_io import write_obj

    for sub in ("info", "mesh", layout.PIECES_DIR, "mjcf"):
        (tmp / sub).mkdir(parents=True, exist_ok=True)
    write_obj(
        tmp / layout.MESH_NORMALIZED,
        mesh.vertices,
        mesh.faces,
        header=f"{object_id}: cleaned source, normalised frame",
    )
    write_obj(
        tmp / layout.MESH_SIMPLIFIED,
        surface.vertices,
        surface.faces,
        header=f"{object_id}: query surface",
    )
    piece_names = []
    all_v, all_f, offset = [], [], 0
    for k, (pv, pf) in enumerate(pieces):
        write_obj(tmp / layout.piece_path(k), pv, pf, header=f"{object_id}: convex piece {k}")
        piece_names.append(layout.PIECE_PATTERN.format(k=k))
        all_v.append(pv)
        all_f.append(pf + offset)
        offset += len(pv)
    write_obj(
        tmp / layout.MESH_COACD,
        np.concatenate(all_v),
        np.concatenate(all_f),
        header=f"{object_id}: convex pieces",
    )
    (tmp / layout.URDF).write_text(layout.urdf_xml(object_id, [f"meshes/{n}" for n in piece_names], props))
    (tmp / layout.MJCF).write_text(layout.mjcf_xml(object_id, piece_names, props, meshdir="../urdf/meshes"))
    layout.write_json(
        tmp / layout.INFO_SIMPLIFIED,
        {
            "mass": props["mass"],
            "density": 1.0,
            "scale": 1.0,
            "gravity_center": props["center_of_mass"],
            "obb": obb["corners"],
        },
    )


def _prepared_info(
    object_id: str,
    source: Path,
    sha: str,
    mesh: _Normalised,
    changes: list[str],
    stats: dict[str, Any],
    surface: Any,
    n_pieces: int,
    props: dict[str, Any],
    obb: Any,
    params: PrepareParams,
    timings: dict[str, float],
) -> dict[str, Any]:
    """``info/prepared.json``: where the object came from, what was done to it, its quality."""
    from dexonomy_core.objects.cache import params_hash

    src = mesh.source_stats
    return {
        "schema_version": layout.SCHEMA_VERSION,
        "id": object_id,
        "source": {
            "path": str(source.resolve()),
            "sha256": sha,
            "bytes": source.stat().st_size,
            "vertices": src["vertices_in"],
            "faces": src["faces_in"],
            "shells": src["shells"],
            "boundary_edges": src["boundary_edges"],
            "nonmanifold_edges": src["nonmanifold_edges"],
        },
        "normalisation": {
            "rule": "p_normalised = (p_source - center) * scale",
            "center": mesh.centre.tolist(),
            "scale": mesh.scale,
            "source_diagonal": mesh.diagonal,
            "units_guess": mesh.units,
        },
        "repairs": [r.to_json() for r in mesh.repairs],
        "accepted_shape_changes": changes,
        "query_surface": {
            **stats,
            "genus": surface.genus,
            "grid_h": surface.grid_h,
            "target_vertices": surface.target_vertices,
            "dropped_volume_fraction": surface.dropped_volume_fraction,
        },
        "decomposition": {"pieces": n_pieces, "tool": "coacd"},
        "mass_properties": props,
        "obb": obb,
        "quality": {
            **surface.quality,
            "volume_winding": surface.volume_winding,
            "volume_winding_se": surface.volume_winding_se,
        },
        "tools": tool_versions(),
        "params": params.to_json(),
        "params_hash": params_hash(params.to_json()),
        "timings_s": {k: round(v, 4) for k, v in timings.items()},
    }


def prepare_object(
    source: str | Path,
    objects_dir: str | Path,
    object_id: str,
    params: PrepareParams | None = None,
    source_sha256: str | None = None,
    accept_repairs: bool = False,
) -> dict[str, Any]:
    """Run the whole pipeline on one source file and publish ``objects_dir/<object_id>/``.

    Args:
        source: a mesh file.
        objects_dir: the objects folder (created if needed).
        object_id: the folder name to publish under.
        params: preparation parameters (defaults if None).
        source_sha256: the source's hash if already known.
        accept_repairs: keep an object whose repairs change its shape past the thresholds
            (:func:`shape_changes`); by default it is refused, naming them.

    Returns:
        A summary: ``id``, ``status`` ("ok"), ``pieces``, ``faces``, ``volume``, ``seconds``,
        ``peak_rss_mb``, ``quality``.

    Raises:
        ObjectError: the source was refused; the message says why.
    """
    from dexonomy_core.objects.cache import file_sha256
    from dexonomy_core.objects.decompose import convex_decomposition
    from dexonomy_core.objects.surface import build_query_surface, surface_stats

    params = params or PrepareParams()
    source = Path(source)
    objects_dir = Path(objects_dir)
    started = time.perf_counter()
    timings: dict[str, float] = {}
    sha = source_sha256 or file_sha256(source)
    mesh = _load_and_normalise(source, params, timings)
    repairs = mesh.repairs

    try:
        surface = build_query_surface(mesh.vertices, mesh.faces, params, name=str(source))
    except ObjectError as exc:
        nonfinite = [r for r in repairs if r.kind == "nonfinite_vertices"]
        if nonfinite:  # the refusal may be the NaN drop's doing: say so
            raise ObjectError(f"{exc.what} (after: {nonfinite[0].detail})", exc.fix) from None
        raise
    repairs.extend(surface.repairs)
    changes = shape_changes(repairs, surface.quality, mesh.source_stats["vertices_in"])
    if changes and not accept_repairs:
        raise ObjectError(
            f"{source}: the repairs change the shape: {'; '.join(changes)}",
            "fix the mesh, or pass --accept-repairs to keep the repaired object",
        )
    timings.update(surface.timings)

    t0 = time.perf_counter()
    pieces = convex_decomposition(surface.vertices, surface.faces, params)
    timings["decompose"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    props = mass_properties(surface.vertices, surface.faces)
    obb = oriented_box(surface.vertices)
    stats = surface_stats(surface.vertices, surface.faces)
    if not (stats["watertight"] and stats["winding_consistent"] and props["volume"] > 0):
        raise ObjectError(
            f"{source}: internal error, the query surface is not closed and outward", "report this mesh"
        )

    objects_dir.mkdir(parents=True, exist_ok=True)
    tmp = layout.new_tmp_dir(objects_dir, object_id)
    try:
        _write_meshes(tmp, object_id, mesh, surface, pieces, props, obb)
        timings["write"] = time.perf_counter() - t0
        seconds = time.perf_counter() - started
        peak_rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        info = _prepared_info(
            object_id, source, sha, mesh, changes, stats, surface, len(pieces), props, obb, params, timings
        )
        info.update(seconds=round(seconds, 3), peak_rss_mb=round(peak_rss_mb, 1))
        layout.write_json(tmp / layout.INFO_PREPARED, info)
        layout.publish(tmp, objects_dir / object_id)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return {
        "id": object_id,
        "status": "ok",
        "pieces": len(pieces),
        "faces": stats["faces"],
        "vertices": stats["vertices"],
        "volume": props["volume"],
        "seconds": seconds,
        "peak_rss_mb": peak_rss_mb,
        "quality": surface.quality,
        "repairs": [r.kind for r in repairs],
    }
