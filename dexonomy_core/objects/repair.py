"""Clean a raw triangle soup before the remesh, recording every change.

The remesh (:mod:`dexonomy_core.objects.surface`) is robust to holes, internal faces,
non-manifold edges and several shells, because it only asks the generalised winding number of
the soup which points are inside. What it is *not* robust to is garbage that breaks that number:
non-finite vertices, degenerate or duplicated triangles and inverted or inconsistent winding.
This module removes those and says what it did (:class:`Repair` records end up in the object's
``info/prepared.json``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from dexonomy_core.errors import ObjectError


@dataclass(frozen=True)
class Repair:
    """One change made to the source mesh (or one defect found and handled downstream).

    Attributes:
        kind: short machine-readable name (``nonfinite_vertices``, ``degenerate_faces``, ...).
        count: how many elements were concerned.
        detail: one sentence a person understands.
    """

    kind: str
    count: int
    detail: str

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class RepairedMesh:
    """A cleaned triangle soup in source units, and what was done to it.

    Attributes:
        vertices: (N, 3) float64, source units and frame.
        faces: (M, 3) int64, counter-clockwise seen from outside.
        repairs: what was changed or found, in order.
        stats: counts measured on the input (``faces_in``, ``vertices_in``, ``shells``,
            ``boundary_edges``, ``nonmanifold_edges``).
    """

    vertices: np.ndarray
    faces: np.ndarray
    repairs: list[Repair] = field(default_factory=list)
    stats: dict[str, Any] = field(default_factory=dict)


def guess_units(diagonal: float) -> str:
    """Guess the length unit of a hand-graspable object from its AABB diagonal in file units.

    Objects a hand grasps are 2 cm to 1.5 m across: a diagonal above 3 is taken as millimetres.

    Returns:
        ``"m"`` or ``"mm"``.
    """
    return "mm" if diagonal > 3.0 else "m"


def repair_mesh(vertices: np.ndarray, faces: np.ndarray, name: str = "mesh") -> RepairedMesh:
    """Remove what would break the winding number; make the winding consistent and outward.

    Steps, each recorded when it changes anything: drop triangles touching NaN/inf vertices;
    merge coincident vertices (scans split them at texture seams); drop degenerate triangles
    (repeated vertex or zero area); drop duplicated triangles (a pair of opposite copies cancels,
    so both go); make the winding consistent within each shell and flip every shell whose
    enclosed signed volume is negative (inverted normals). Boundary and non-manifold edges and
    the number of shells are counted and recorded but left to the remesh, which closes holes and
    removes internal faces.

    Args:
        vertices: (N, 3) float, source units.
        faces: (M, 3) int.
        name: used in error messages (the source path).

    Returns:
        The cleaned soup with its repair records.

    Raises:
        ObjectError: nothing usable is left, or the mesh is flat (it encloses no volume).
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    repairs: list[Repair] = []
    stats: dict[str, Any] = {"vertices_in": len(vertices), "faces_in": len(faces)}
    faces = _drop_nonfinite(vertices, faces, repairs, name)
    after_nan = (
        f" once the {repairs[0].count} NaN/inf vertices and their triangles are dropped" if repairs else ""
    )
    lo, diagonal = _solid_extent(vertices, faces, name, after_nan)
    vertices, faces = _merge_vertices(vertices, faces, lo, diagonal, repairs)
    faces = _drop_degenerate(vertices, faces, diagonal, repairs)
    if len(faces) == 0:
        raise ObjectError(
            f"{name}: every triangle is degenerate (zero area){after_nan}", "re-export the mesh"
        )
    faces = _drop_duplicates(faces, repairs)
    used, remap = np.unique(faces, return_inverse=True)  # unreferenced vertices
    if len(used) < len(vertices):
        vertices = vertices[used]
        faces = remap.reshape(-1, 3)
    faces = _orient_outward(vertices, faces, repairs, stats)
    stats["vertices_clean"] = len(vertices)
    stats["faces_clean"] = len(faces)
    stats["diagonal"] = diagonal
    return RepairedMesh(vertices=vertices, faces=faces, repairs=repairs, stats=stats)


def _drop_nonfinite(vertices: np.ndarray, faces: np.ndarray, repairs: list[Repair], name: str) -> np.ndarray:
    """The triangles whose vertices are all finite."""
    finite_vertex = np.isfinite(vertices).all(axis=1)
    if not finite_vertex.all():
        bad_faces = ~finite_vertex[faces].all(axis=1)
        faces = faces[~bad_faces]
        repairs.append(
            Repair(
                "nonfinite_vertices",
                int((~finite_vertex).sum()),
                f"{int((~finite_vertex).sum())} vertices were NaN/inf; the {int(bad_faces.sum())} triangles using them were dropped",
            )
        )
    if len(faces) == 0:
        raise ObjectError(f"{name}: every triangle uses a NaN/inf vertex", "re-export the mesh")
    return faces


def _solid_extent(
    vertices: np.ndarray, faces: np.ndarray, name: str, after_nan: str
) -> tuple[np.ndarray, float]:
    """The used vertices' AABB corner and diagonal; an error for a point or a flat mesh."""
    used = np.unique(faces)
    lo, hi = vertices[used].min(axis=0), vertices[used].max(axis=0)
    diagonal = float(np.linalg.norm(hi - lo))
    if not diagonal > 0:
        raise ObjectError(f"{name}: all vertices coincide{after_nan}", "give a mesh with a non-zero extent")
    extent = hi - lo
    if extent.min() <= 1e-9 * diagonal:
        raise ObjectError(
            f"{name}: the mesh is flat (extent {extent.tolist()}): it encloses no volume{after_nan}",
            "re-export the mesh without NaN/inf vertices" if after_nan else "give a solid object",
        )
    return lo, diagonal


def _merge_vertices(
    vertices: np.ndarray, faces: np.ndarray, lo: np.ndarray, diagonal: float, repairs: list[Repair]
) -> tuple[np.ndarray, np.ndarray]:
    """Coincident vertices merged (relative tolerance 1e-9 of the diagonal), unreferenced and
    non-finite ones dropped."""
    quantum = 1e-9 * diagonal
    used, remap = np.unique(faces, return_inverse=True)
    vertices, faces = vertices[used], remap.reshape(-1, 3)
    keys = np.round((vertices - lo) / quantum).astype(np.int64)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    n_merged = len(vertices) - len(first)
    if n_merged:
        repairs.append(
            Repair("merged_vertices", int(n_merged), f"merged {n_merged} coincident vertices (texture seams)")
        )
    return vertices[first], inverse[faces]


def _drop_degenerate(
    vertices: np.ndarray, faces: np.ndarray, diagonal: float, repairs: list[Repair]
) -> np.ndarray:
    """The triangles with three distinct vertices and a non-zero area."""
    repeated = (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 0] == faces[:, 2])
    tri = vertices[faces]
    area2 = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    degenerate = repeated | (area2 <= 1e-14 * diagonal**2)
    if degenerate.any():
        faces = faces[~degenerate]
        repairs.append(
            Repair(
                "degenerate_faces",
                int(degenerate.sum()),
                f"dropped {int(degenerate.sum())} zero-area triangles",
            )
        )
    return faces


def _drop_duplicates(faces: np.ndarray, repairs: list[Repair]) -> np.ndarray:
    """One triangle per vertex set: copies of one orientation become one, opposite ones cancel."""
    sorted_faces = np.sort(faces, axis=1)
    _, group, counts = np.unique(sorted_faces, axis=0, return_inverse=True, return_counts=True)
    group = group.reshape(-1)
    if not (counts > 1).any():
        return faces
    parity = _orientation_parity(faces)
    keep = np.ones(len(faces), dtype=bool)
    order = np.argsort(group, kind="stable")
    starts = np.concatenate([[0], np.cumsum(counts)])
    n_dup = 0
    for g in np.nonzero(counts > 1)[0]:
        members = order[starts[g] : starts[g + 1]]
        net = int(parity[members].sum())  # +1 / -1 per copy
        keep[members] = False
        n_dup += len(members)
        if net != 0:  # keep one copy in the dominant orientation
            dominant = members[parity[members] == np.sign(net)]
            keep[dominant[0]] = True
            n_dup -= 1
    repairs.append(
        Repair("duplicate_faces", int(n_dup), f"dropped {n_dup} duplicated triangles (opposite pairs cancel)")
    )
    return faces[keep]


def _orient_outward(
    vertices: np.ndarray, faces: np.ndarray, repairs: list[Repair], stats: dict[str, Any]
) -> np.ndarray:
    """Edges and shells counted (left to the remesh), the winding made consistent and every
    shell turned to enclose a positive volume."""
    import trimesh

    mesh = trimesh.Trimesh(vertices, faces, process=False, validate=False)
    _, edge_counts = np.unique(mesh.edges_sorted, axis=0, return_counts=True)
    stats["boundary_edges"] = int((edge_counts == 1).sum())
    stats["nonmanifold_edges"] = int((edge_counts > 2).sum())
    shells = trimesh.graph.connected_components(mesh.face_adjacency, nodes=np.arange(len(faces)), min_len=1)
    stats["shells"] = len(shells)
    if stats["boundary_edges"]:
        repairs.append(
            Repair(
                "open_surface",
                stats["boundary_edges"],
                f"{stats['boundary_edges']} boundary edges: holes are closed by the winding-number remesh",
            )
        )
    if stats["nonmanifold_edges"]:
        repairs.append(
            Repair(
                "nonmanifold_edges",
                stats["nonmanifold_edges"],
                f"{stats['nonmanifold_edges']} edges shared by 3+ triangles: resolved by the remesh",
            )
        )
    if len(shells) > 1:
        repairs.append(
            Repair("several_shells", len(shells), f"{len(shells)} disconnected shells: united by the remesh")
        )

    if not mesh.is_winding_consistent:
        before = faces.copy()
        trimesh.repair.fix_winding(mesh)
        faces = np.asarray(mesh.faces, dtype=np.int64)
        changed = int((faces != before).any(axis=1).sum())
        if changed:
            repairs.append(
                Repair(
                    "inconsistent_winding",
                    changed,
                    f"re-oriented {changed} triangles to agree with their neighbours",
                )
            )

    flipped_faces = 0
    flipped_shells = 0
    for shell in shells:
        tri = vertices[faces[shell]]
        ref = tri.reshape(-1, 3).mean(axis=0)
        a, b, c = tri[:, 0] - ref, tri[:, 1] - ref, tri[:, 2] - ref
        signed_volume = float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum()) / 6.0
        if signed_volume < 0:
            faces[shell] = faces[shell][:, ::-1]
            flipped_faces += len(shell)
            flipped_shells += 1
    if flipped_shells:
        repairs.append(
            Repair(
                "inverted_normals",
                flipped_faces,
                f"{flipped_shells} shell(s) were inside-out ({flipped_faces} triangles flipped)",
            )
        )
    return faces


def _orientation_parity(faces: np.ndarray) -> np.ndarray:
    """+1 if a triangle's indices are an even rotation of their sorted order, else -1."""
    a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
    even = ((a < b) & (b < c)) | ((b < c) & (c < a)) | ((c < a) & (a < b))
    return np.where(even, 1, -1)
