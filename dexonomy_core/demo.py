"""The bundled default job: objects the project makes itself with trimesh (no download)."""

from __future__ import annotations

from pathlib import Path


def demo_meshes() -> dict[str, object]:
    """A box, a cylinder, a sphere and a mug-like shape (cup with a handle), in metres."""
    import trimesh

    box = trimesh.creation.box((0.08, 0.05, 0.05)).subdivide().subdivide()
    cylinder = trimesh.creation.cylinder(radius=0.03, height=0.1, sections=48)
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.04)
    cup = trimesh.creation.cylinder(radius=0.035, height=0.09, sections=48)
    hollow = trimesh.creation.cylinder(radius=0.029, height=0.09, sections=48)
    hollow.apply_translation((0, 0, 0.008))
    handle = trimesh.creation.torus(
        major_radius=0.022, minor_radius=0.006, major_sections=32, minor_sections=12
    )
    handle.apply_transform(trimesh.transformations.rotation_matrix(1.5708, (1, 0, 0)))
    handle.apply_translation((0.045, 0, 0))
    mug = trimesh.boolean.union(
        [trimesh.boolean.difference([cup, hollow], engine="manifold"), handle], engine="manifold"
    )
    return {"box": box, "cylinder": cylinder, "sphere": sphere, "mug": mug}


def make_demo_objects(objects_dir: Path) -> list[str]:
    """Write the demo meshes and prepare them into ``objects_dir`` (cached: a second call is
    instant). Returns the object ids."""
    from dexonomy_core.objects.batch import prepare_batch

    src = objects_dir / "_sources"
    src.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, mesh in demo_meshes().items():
        path = src / f"{name}.obj"
        if not path.exists():
            mesh.export(path)  # type: ignore[attr-defined]
        paths.append(path)
    prepare_batch(paths, objects_dir, jobs=1)
    return sorted(demo_meshes())
