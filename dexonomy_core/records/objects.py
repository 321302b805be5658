"""The record of a prepared object (the folder layout is written by ``dexonomy_core.objects``)."""

# ruff: noqa: RUF009  (array()/record() are dataclass field factories, like dataclasses.field)

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.records.base import Record, RecordError, array


@dataclass(frozen=True, eq=False)
class PreparedObject(Record):
    """A prepared object: normalised meshes, convex pieces and mass properties.

    Units: the normalised mesh has its AABB centred at the origin and an AABB diagonal of 2
    (object frame, "normalised units"); at scale ``s`` one normalised unit is ``s`` metres. Mass
    properties are for density 1 and scale 1 in normalised units; :meth:`mass_properties` turns
    them into SI values for a scale and a total mass.

    Attributes:
        id: object id (folder name).
        folder: absolute path of the object folder (docs/protocol.md "Object folder" layout).
        query_mesh: path, relative to ``folder``, of the closed query surface
            (``mesh/simplified.obj``) used for nearest-point and inside tests.
        normalised_mesh: path, relative to ``folder``, of the full normalised mesh.
        convex_pieces: paths, relative to ``folder``, of the convex pieces
            (``urdf/meshes/convex_piece_<k>.obj``).
        mjcf: path, relative to ``folder``, of the MJCF fragment of the pieces (``""`` if none).
        source: path of the source mesh file.
        source_sha256: hex SHA-256 of the source file.
        source_offset: (3,) float64, source units: the source AABB centre;
            ``p_source = p_normalised * source_scale + source_offset``.
        source_scale: source units per normalised unit (half the source AABB diagonal).
        volume: volume of the query surface, normalised units³.
        mass: mass at density 1, scale 1 (= volume of the convex pieces or of the surface).
        center_of_mass: (3,) float64, normalised units, object frame.
        inertia: (3, 3) float64, inertia tensor about the centre of mass at density 1, scale 1,
            object-frame axes.
        info: every other field of ``info/*.json`` (OBB, tool versions, repairs...).
    """

    id: str
    folder: str
    query_mesh: str = "mesh/simplified.obj"
    normalised_mesh: str = ""
    convex_pieces: tuple[str, ...] = ()
    mjcf: str = ""
    source: str = ""
    source_sha256: str = ""
    source_offset: np.ndarray = array(np.float64, (3,), default=np.zeros(3), doc="source units")
    source_scale: float = 1.0
    volume: float = float("nan")
    mass: float = float("nan")
    center_of_mass: np.ndarray = array(
        np.float64, (3,), default=np.zeros(3), doc="normalised units, object frame"
    )
    inertia: np.ndarray = array(
        np.float64, (3, 3), default=np.full((3, 3), np.nan), doc="density 1, scale 1, about the COM"
    )
    info: dict[str, Any] | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.id:
            raise RecordError("a prepared object has an empty id", "give it the folder name")
        if self.info is None:
            object.__setattr__(self, "info", {})

    def path(self, relative: str) -> Path:
        """Absolute path of a file of the object folder."""
        return Path(self.folder) / relative

    @property
    def query_mesh_path(self) -> Path:
        return self.path(self.query_mesh)

    @property
    def convex_piece_paths(self) -> list[Path]:
        return [self.path(p) for p in self.convex_pieces]

    def mass_properties(self, scale: float, mass: float) -> tuple[np.ndarray, np.ndarray]:
        """Centre of mass and inertia of the object at ``scale`` with total ``mass``.

        Args:
            scale: metres per normalised unit (object AABB diagonal = 2 * scale metres).
            mass: total mass, kg (validation uses 0.1 kg).

        Returns:
            ``(com (3,) metres, object frame; inertia (3, 3) kg·m² about the COM)``.
        """
        if not (np.isfinite(self.mass) and self.mass > 0):
            raise RecordError(
                f"object {self.id!r} has no valid mass ({self.mass})", "prepare the object again"
            )
        # Inertia at density 1 scales as scale^5; at fixed total mass as mass * scale^2.
        inertia = self.inertia * (mass / self.mass) * scale**2
        return self.center_of_mass * scale, inertia
