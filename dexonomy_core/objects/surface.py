"""The query surface: one closed, outward-oriented shell that follows the outer surface.

Method (all in the normalised frame, AABB diagonal 2):

1. Inside/outside of the (possibly open, self-intersecting, multi-shell) soup comes from the
   generalised winding number (>= 0.5 is inside), so holes are capped and internal faces vanish.
2. A narrow-band signed distance grid: a coarse pass finds the cells near the soup, the fine
   points there get ``±`` unsigned distance (sign from the winding number); every connected
   region of far points gets one sign, read from a few of its points (a region whose samples
   disagree is evaluated point by point). Regions of "inside" not connected to the outside of the
   grid (internal cavities, bubbles between internal faces) are filled.
3. Marching cubes (scikit-image, Lewiner) on that grid; the largest component is kept.
4. Quadric decimation (fast-simplification) to about ``target_vertices``, then a manifold3d
   round trip, which guarantees a closed 2-manifold. If decimation changes the volume by more
   than ``simplify_volume_tol`` (thin walls collapsing), the target is doubled and it retries.

The grid step follows the thinnest part one can infer cheaply: ``t = 2 V / A`` (the wall
thickness of a thin shell, volume over half the area), ``h = clip(t / 2.5, h_min, h_max)``; if
the marching-cubes volume still falls short of the winding-number volume, ``h`` is refined.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from dexonomy_core.errors import ObjectError
from dexonomy_core.objects.repair import Repair

if TYPE_CHECKING:
    from dexonomy_core.objects.prepare import PrepareParams
    from dexonomy_core.objects.winding import SoupQuery


@dataclass
class QuerySurface:
    """The result of :func:`build_query_surface`.

    Attributes:
        vertices: (N, 3) float64, normalised object frame.
        faces: (M, 3) int64, counter-clockwise from outside; one closed 2-manifold shell.
        grid_h: marching-cubes grid step used, normalised units.
        target_vertices: decimation target finally used.
        genus: topological genus (a torus or a mug: 1).
        volume: enclosed volume, normalised units cubed.
        volume_winding: the source's winding-number volume (Monte Carlo), normalised units cubed.
        volume_winding_se: its standard error.
        dropped_volume_fraction: volume of the marching-cubes components dropped (fragments).
        quality: ``dist_median`` / ``dist_p95`` (from surface samples to the source soup,
            normalised units), ``volume_ratio`` (volume / volume_winding) and
            ``invented_fraction`` (share of samples farther than ``invented_distance``: hole caps).
        repairs: what the remesh changed that a person should know.
        timings: seconds per step.
    """

    vertices: np.ndarray
    faces: np.ndarray
    grid_h: float
    target_vertices: int
    genus: int
    volume: float
    volume_winding: float
    volume_winding_se: float
    dropped_volume_fraction: float
    quality: dict[str, float] = field(default_factory=dict)
    repairs: list[Repair] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)


def signed_distance_grid(
    query: SoupQuery, lo: np.ndarray, hi: np.ndarray, h: float, seed: int, coarse: int = 4, band: float = 2.0
) -> tuple[np.ndarray, np.ndarray]:
    """Narrow-band signed distance on a regular grid, internal cavities filled.

    Args:
        query: the soup.
        lo, hi: (3,) box to cover (it is padded by ``3 * coarse * h``), normalised frame.
        h: grid step, normalised units.
        seed: seed for the per-region sign samples.
        coarse: fine steps per coarse cell of the first pass.
        band: half-width of the exact-distance band, in grid steps.

    Returns:
        ``(sdf, origin)``: (nx, ny, nz) float32, negative inside, exact within ``band * h`` of the
        soup and ``±band * h`` beyond; (3,) float64 position of grid point (0, 0, 0).
    """
    import scipy.ndimage as ndi

    pad = 3 * coarse * h
    # An irrational fraction of a step keeps grid points off axis-aligned faces (a box): samples
    # exactly on the surface make marching cubes emit degenerate, non-manifold triangles.
    origin = np.asarray(lo, dtype=np.float64) - pad - (np.sqrt(2.0) - 1.0) * h
    n_coarse = np.ceil((np.asarray(hi) + pad - origin) / (coarse * h)).astype(int)
    shape = tuple(int(x) for x in n_coarse * coarse + 1)

    centres = [origin[k] + coarse * h * (np.arange(n_coarse[k]) + 0.5) for k in range(3)]
    coarse_points = np.stack(np.meshgrid(*centres, indexing="ij"), axis=-1).reshape(-1, 3)
    radius = coarse * h * np.sqrt(3.0) / 2.0 + band * h * 1.01
    dist_coarse, _ = query.query(coarse_points, max_dist=radius)
    near_cells = np.argwhere((dist_coarse >= 0).reshape(tuple(n_coarse)))

    near = np.zeros(shape, dtype=bool)
    for di in range(coarse + 1):
        for dj in range(coarse + 1):
            for dk in range(coarse + 1):
                near[
                    near_cells[:, 0] * coarse + di,
                    near_cells[:, 1] * coarse + dj,
                    near_cells[:, 2] * coarse + dk,
                ] = True
    near_index = np.argwhere(near)
    dist, sign = query.query(origin + near_index * h, max_dist=band * h)
    sdf = np.full(shape, np.nan, dtype=np.float32)
    hit = dist >= 0
    sdf[tuple(near_index[hit].T)] = np.where(sign[hit] < 0, -dist[hit], dist[hit])
    del near, near_index, dist, sign

    # Far regions: one sign each, from a few samples (all of them if the samples disagree).
    far = np.isnan(sdf)
    labels, n_labels = ndi.label(far)
    flat_labels = labels.reshape(-1)
    order = np.argsort(flat_labels, kind="stable")
    counts = np.bincount(flat_labels, minlength=n_labels + 1)
    starts = np.concatenate([[0], np.cumsum(counts)])
    rng = np.random.default_rng(seed)
    picks, owners = [], []
    for label in range(1, n_labels + 1):
        members = order[starts[label] : starts[label + 1]]
        chosen = members if len(members) <= 16 else rng.choice(members, 16, replace=False)
        picks.append(chosen)
        owners.append(np.full(len(chosen), label))
    region_sign = np.zeros(n_labels + 1, dtype=np.float32)
    flat_sdf = sdf.reshape(-1)
    if picks:
        pick = np.concatenate(picks)
        owner = np.concatenate(owners)
        _, s = query.query(origin + np.array(np.unravel_index(pick, shape)).T * h)
        inside_votes = np.bincount(owner, weights=(s < 0), minlength=n_labels + 1)
        totals = np.bincount(owner, minlength=n_labels + 1)
        for label in range(1, n_labels + 1):
            if inside_votes[label] == totals[label]:
                region_sign[label] = -1.0
            elif inside_votes[label] == 0:
                region_sign[label] = 1.0
            else:  # a hole wider than the band joins inside and outside: evaluate every point
                members = order[starts[label] : starts[label + 1]]
                _, s_all = query.query(origin + np.array(np.unravel_index(members, shape)).T * h)
                flat_sdf[members] = np.where(s_all < 0, -band * h, band * h)
        resolved = region_sign[flat_labels] != 0
        flat_sdf[resolved] = region_sign[flat_labels[resolved]] * band * h
    flat_sdf[np.isnan(flat_sdf)] = band * h  # (cannot happen; keeps the grid finite)

    # Fill internal cavities: outside = what is connected to the grid's corner.
    outside_labels, _ = ndi.label(sdf > 0)
    cavity = (sdf > 0) & (outside_labels != outside_labels[0, 0, 0])
    sdf[cavity] = -sdf[cavity]
    return sdf, origin


def _choose_step(volume: float, area: float, extent: np.ndarray, params: PrepareParams) -> float:
    thickness = 2.0 * volume / max(area, 1e-12)
    h = float(np.clip(thickness / params.cells_per_thickness, params.grid_h_min, params.grid_h_max))
    h_memory = float((np.prod(extent + 0.1) / params.max_grid_points) ** (1.0 / 3.0))
    return max(h, h_memory)


def _manifold(vertices: np.ndarray, faces: np.ndarray) -> Any:
    """``manifold3d.Manifold`` of a mesh, or None if it is not a closed 2-manifold.

    manifold3d 4 raises ``ManifoldError`` from the constructor where 3.x returned a solid with an
    error status: both mean "not manifold" here, never an internal error.
    """
    import manifold3d

    try:
        solid = manifold3d.Manifold(
            manifold3d.Mesh(
                np.ascontiguousarray(vertices, dtype=np.float32), np.ascontiguousarray(faces, dtype=np.uint32)
            )
        )
    except manifold3d.ManifoldError:
        return None
    if solid.status() != manifold3d.Error.NoError:
        return None
    return solid


def _largest_component(
    vertices: np.ndarray, faces: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float, float, int]:
    """Keep the largest-volume component. Returns (v, f, its volume, dropped fraction, n comps)."""
    import trimesh

    merged = trimesh.Trimesh(vertices, faces, process=True, validate=False)
    solid = _manifold(merged.vertices, merged.faces)
    if solid is None:
        parts = merged.split(only_watertight=False)
        volumes = np.array([abs(p.volume) for p in parts])
        best = parts[int(np.argmax(volumes))]
        return (
            np.asarray(best.vertices),
            np.asarray(best.faces),
            float(volumes.max()),
            1.0 - float(volumes.max() / volumes.sum()) if volumes.sum() > 0 else 0.0,
            len(parts),
        )
    pieces = solid.decompose()
    volumes = np.array([p.volume() for p in pieces])
    best = pieces[int(np.argmax(volumes))]
    mesh = best.to_mesh()
    total = float(volumes.sum())
    return (
        np.asarray(mesh.vert_properties[:, :3], dtype=np.float64),
        np.asarray(mesh.tri_verts, dtype=np.int64),
        float(volumes.max()),
        1.0 - float(volumes.max()) / total if total > 0 else 0.0,
        len(pieces),
    )


def _as_manifold(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, int] | None:
    """manifold3d round trip; None if the mesh is not a closed 2-manifold. Returns (v, f, genus)."""
    solid = _manifold(vertices, faces)
    if solid is None or solid.is_empty():
        return None
    if len(solid.decompose()) != 1:
        return None
    mesh = solid.to_mesh()
    return (
        np.asarray(mesh.vert_properties[:, :3], dtype=np.float64),
        np.asarray(mesh.tri_verts, dtype=np.int64),
        int(solid.genus()),
    )


def _volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    tri = vertices[faces]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum()) / 6.0


class _RemeshFailed(Exception):
    """The remesh at grid step ``h`` gave no usable surface; ``error`` says why to the user.

    ``thin_walls``: the grid was already at its finest step, so thickening may help.
    """

    def __init__(self, error: ObjectError, h: float, thin_walls: bool) -> None:
        super().__init__(str(error))
        self.error, self.h, self.thin_walls = error, h, thin_walls


@dataclass
class _Remeshed:
    result: tuple[np.ndarray, np.ndarray, int]
    h: float
    target: int
    dropped: float
    repairs: list[Repair]
    timings: dict[str, float]


def _remesh(
    query: SoupQuery,
    lo: np.ndarray,
    hi: np.ndarray,
    h: float,
    params: PrepareParams,
    volume_w: float,
    volume_se: float,
    name: str,
    dilate: float,
) -> _Remeshed:
    """Marching cubes (refining the grid while volume is missing), largest component, decimation.

    ``dilate`` > 0 takes the level set at that distance outside the surface (thin walls).

    Raises:
        _RemeshFailed: no closed surface holding the winding-number volume could be made.
    """
    from skimage.measure import marching_cubes

    repairs: list[Repair] = []
    timings: dict[str, float] = {}
    at_finest = dilate > 0
    t0 = time.perf_counter()
    for attempt in range(params.max_refinements + 1):
        sdf, origin = signed_distance_grid(query, lo, hi, h, seed=params.seed)
        if dilate:
            sdf -= np.float32(dilate)
        at_finest = at_finest or h <= params.grid_h_min * 1.0001
        if not (sdf.min() < 0.0 < sdf.max()):  # no grid point inside: thinner than the grid
            if not at_finest and attempt < params.max_refinements:
                h = max(h * 0.6, params.grid_h_min)
                continue
            raise _RemeshFailed(
                ObjectError(
                    f"{name}: the remesh found no solid at grid step {h:.4g}: the object is thinner than "
                    "the grid everywhere (a sheet, or a solid squashed flat)",
                    "give a solid object with some thickness",
                ),
                h,
                at_finest,
            )
        mc_v, mc_f, _, _ = marching_cubes(-sdf, level=0.0, spacing=(h, h, h))
        del sdf
        mc_v = mc_v.astype(np.float64) + origin
        mc_f = np.asarray(mc_f, dtype=np.int64)[:, ::-1]
        if len(mc_f) == 0:
            raise _RemeshFailed(
                ObjectError(f"{name}: the remesh found no solid at grid step {h:.4g}", "give a solid object"),
                h,
                at_finest,
            )
        cv, cf, c_volume, dropped, n_components = _largest_component(mc_v, mc_f)
        total = c_volume / max(1.0 - dropped, 1e-9)  # every component
        short = total < (1.0 - params.volume_tol) * volume_w - 3.0 * volume_se
        if not short or at_finest or attempt == params.max_refinements:
            break
        h = max(h * 0.6, params.grid_h_min)
    timings["remesh"] = time.perf_counter() - t0
    if attempt:
        repairs.append(
            Repair(
                "grid_refined",
                attempt,
                f"thin walls: the remesh grid was refined {attempt} time(s) to step {h:.4g}",
            )
        )
    if dropped > params.max_dropped_fraction:
        raise _RemeshFailed(
            ObjectError(
                f"{name}: the mesh is {n_components} separate bodies; the largest holds only {1 - dropped:.0%} of the volume",
                "prepare each body as its own file, or join them into one solid",
            ),
            h,
            at_finest,
        )
    if total < 0.5 * volume_w:
        raise _RemeshFailed(
            ObjectError(
                f"{name}: the surface does not bound a solid (the remesh keeps {total / volume_w:.0%} of the "
                "winding-number volume): an open sheet or a surface with very large holes",
                "give a closed or nearly closed surface (a sheet needs a thickness, e.g. Blender's Solidify)",
            ),
            h,
            at_finest,
        )
    if n_components > 1:
        repairs.append(
            Repair(
                "dropped_fragments",
                n_components - 1,
                f"dropped {n_components - 1} loose fragment(s) holding {dropped:.2%} of the volume",
            )
        )

    t0 = time.perf_counter()
    import fast_simplification

    target = params.target_vertices
    result = None
    while True:
        if len(cv) > target * 1.05:
            reduction = 1.0 - (2.0 * target) / len(cf)
            sv, sf = fast_simplification.simplify(
                cv, cf, target_reduction=float(np.clip(reduction, 0.0, 0.999))
            )
        else:
            sv, sf = cv, cf
        result = _as_manifold(sv, sf)
        if result is not None:
            vol = _volume(result[0], result[1])
            if abs(abs(vol) / c_volume - 1.0) <= params.simplify_volume_tol:
                break
        if target >= params.max_target_vertices or len(cv) <= target * 1.05:
            result = None
            break
        target *= 2
    if result is None:  # keep the marching-cubes surface, decimated by manifold3d with a bound on the error
        solid = _manifold(cv, cf)
        if solid is None:
            raise _RemeshFailed(
                ObjectError(
                    f"{name}: the remesh could not make a closed 2-manifold surface at grid step {h:.4g} "
                    "(walls or gaps thinner than the grid pinch it)",
                    "thicken the thinnest walls, or widen the narrowest gaps, of the mesh",
                ),
                h,
                at_finest,
            )
        simplified = solid.simplify(0.25 * h)
        mesh = simplified.to_mesh()
        result = (
            np.asarray(mesh.vert_properties[:, :3], np.float64),
            np.asarray(mesh.tri_verts, np.int64),
            int(simplified.genus()),
        )
        repairs.append(
            Repair(
                "decimation_fallback",
                len(result[0]),
                "quadric decimation changed the volume: used manifold3d simplification",
            )
        )
        target = len(result[0])
    elif target != params.target_vertices:
        repairs.append(
            Repair(
                "more_vertices",
                target,
                f"thin walls: the query surface keeps about {target} vertices instead of {params.target_vertices}",
            )
        )
    timings["simplify"] = time.perf_counter() - t0
    return _Remeshed(
        result=result,
        h=float(h),
        target=int(target),
        dropped=float(dropped),
        repairs=repairs,
        timings=timings,
    )


def build_query_surface(
    vertices: np.ndarray, faces: np.ndarray, params: PrepareParams, name: str = "mesh"
) -> QuerySurface:
    """Remesh a cleaned, normalised soup into the query surface (see the module docstring).

    Args:
        vertices: (N, 3) float64, normalised frame (AABB centred, diagonal 2).
        faces: (M, 3) int64.
        params: preparation parameters (grid steps, decimation target, seeds).
        name: used in error messages.

    Returns:
        The query surface and how it was made.

    Raises:
        ObjectError: the soup encloses no volume, is too open (too much of the closed surface would
            be invented), or is several bodies of similar size.
    """
    from dexonomy_core.objects.winding import SoupQuery, monte_carlo_volume

    timings: dict[str, float] = {}
    repairs: list[Repair] = []
    t0 = time.perf_counter()
    query = SoupQuery(vertices, faces)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    volume_w, volume_se = monte_carlo_volume(query, lo, hi, params.volume_samples, params.seed)
    box = float(np.prod(hi - lo))
    if volume_w < 1e-3 * box:
        raise ObjectError(
            f"{name}: the surface encloses no volume (winding-number volume {volume_w / box:.2%} of its box): an open sheet or a wire frame",
            "give a solid object (closed or nearly closed surface)",
        )
    tri = vertices[faces]
    area = float(0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum())
    h = _choose_step(volume_w, area, hi - lo, params)
    timings["winding_volume"] = time.perf_counter() - t0

    try:
        made = _remesh(query, lo, hi, h, params, volume_w, volume_se, name, dilate=0.0)
    except _RemeshFailed as failed:
        if not failed.thin_walls:
            raise failed.error from None
        # Walls thinner than the finest grid fall apart into fragments (or pinch into a
        # non-manifold surface): thicken them so that the grid resolves the wall.
        thickness = 2.0 * volume_w / max(area, 1e-12)
        dilate = float(
            np.clip(
                0.5 * params.cells_per_thickness * failed.h - 0.5 * thickness, 0.5 * failed.h, 1.5 * failed.h
            )
        )
        try:
            made = _remesh(query, lo, hi, failed.h, params, volume_w, volume_se, name, dilate=dilate)
        except _RemeshFailed:
            raise failed.error from None
        made.repairs.insert(
            0,
            Repair(
                "thickened",
                1,
                f"walls about {thickness:.2g} thick (normalised units; the object is 2 across), thinner than the finest "
                f"remesh grid {failed.h:.2g}: every wall was thickened by {dilate:.2g} on each side",
            ),
        )
    repairs.extend(made.repairs)
    timings.update(made.timings)
    h, target, result, dropped = made.h, made.target, made.result, made.dropped
    qv, qf, genus = result
    volume = _volume(qv, qf)
    if volume < 0:
        qf = qf[:, ::-1]
        volume = -volume

    t0 = time.perf_counter()
    samples = _sample_surface(qv, qf, params.quality_samples, params.seed)
    dist = query.distance(samples)
    quality = {
        "dist_median": float(np.median(dist)),
        "dist_p95": float(np.percentile(dist, 95)),
        "volume_ratio": float(volume / volume_w),
        "invented_fraction": float((dist > params.invented_distance).mean()),
    }
    if quality["invented_fraction"] > params.max_invented_fraction:
        raise ObjectError(
            f"{name}: the surface is too open: {quality['invented_fraction']:.0%} of the closed surface lies farther "
            f"than {params.invented_distance} (normalised) from the source, i.e. it had to be invented",
            "close the large holes of the mesh; a one-sided scan or a sheet needs a thickness (e.g. Blender's Solidify)",
        )
    timings["quality"] = time.perf_counter() - t0
    return QuerySurface(
        vertices=qv,
        faces=qf,
        grid_h=float(h),
        target_vertices=int(target),
        genus=genus,
        volume=float(volume),
        volume_winding=float(volume_w),
        volume_winding_se=float(volume_se),
        dropped_volume_fraction=float(dropped),
        quality=quality,
        repairs=repairs,
        timings=timings,
    )


def _sample_surface(vertices: np.ndarray, faces: np.ndarray, count: int, seed: int) -> np.ndarray:
    """(count, 3) points uniformly distributed by area on the triangles (seeded)."""
    rng = np.random.default_rng(seed)
    tri = vertices[faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    chosen = rng.choice(len(faces), size=count, p=area / area.sum())
    r1, r2 = rng.random(count), rng.random(count)
    flip = r1 + r2 > 1
    r1[flip], r2[flip] = 1 - r1[flip], 1 - r2[flip]
    t = tri[chosen]
    return t[:, 0] + r1[:, None] * (t[:, 1] - t[:, 0]) + r2[:, None] * (t[:, 2] - t[:, 0])


def surface_stats(vertices: np.ndarray, faces: np.ndarray) -> dict[str, Any]:
    """Counts used in reports: vertices, faces, watertight, winding consistent."""
    import trimesh

    mesh = trimesh.Trimesh(vertices, faces, process=False, validate=False)
    return {
        "vertices": len(vertices),
        "faces": len(faces),
        "watertight": bool(mesh.is_watertight),
        "winding_consistent": bool(mesh.is_winding_consistent),
    }
