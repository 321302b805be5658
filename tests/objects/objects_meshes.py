"""Test meshes built with trimesh (primitives and booleans) and fast preparation parameters."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from dexonomy_core.objects.prepare import PrepareParams

#: Coarse grid, small decimation target and a low CoACD budget: seconds per object.
FAST = PrepareParams(
    target_vertices=600,
    grid_h_max=0.025,
    grid_h_min=0.012,
    volume_samples=20_000,
    quality_samples=4_000,
    coacd_threshold=0.1,
    coacd_max_hulls=8,
    coacd_resolution=400,
    coacd_mcts_iterations=15,
    coacd_mcts_nodes=5,
    coacd_mcts_max_depth=2,
)


def torus(major: float = 0.05, minor: float = 0.015) -> trimesh.Trimesh:
    """A torus about z (metres): volume 2 pi^2 R r^2, genus 1."""
    return trimesh.creation.torus(
        major_radius=major, minor_radius=minor, major_sections=48, minor_sections=24
    )


def mug() -> trimesh.Trimesh:
    """A mug (metres): a cylinder minus a smaller one from the top, plus a handle torus."""
    outer = trimesh.creation.cylinder(radius=0.04, height=0.1, sections=48)
    inner = trimesh.creation.cylinder(radius=0.034, height=0.1, sections=48)
    inner.apply_translation([0, 0, 0.008])  # 8 mm floor, open at the top
    cup = outer.difference(inner)
    handle = trimesh.creation.torus(
        major_radius=0.025, minor_radius=0.007, major_sections=32, minor_sections=16
    )
    handle.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    handle.apply_translation([0.058, 0, 0])  # its tube enters the wall, its ring stays outside
    return cup.union(handle)


def write(mesh: trimesh.Trimesh, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    mesh.export(path)
    return path


def dish(thickness: float = 0.0005, radius: float = 0.1, depth: float = 0.02) -> trimesh.Trimesh:
    """A closed, thin, shallow dish (metres): a paraboloid cap with a wall ``thickness`` thick."""
    r = np.linspace(0.0, radius, 30)
    z = depth * (r / radius) ** 2
    profile = np.vstack([np.c_[r, z], np.c_[r[::-1], z[::-1] + thickness]])
    return trimesh.creation.revolve(profile, sections=64)
