"""Configuration of the MuJoCo Warp validator: the CPU validator's protocol plus the batch,
the device and the solver settings that calibration varies (docs/decisions/0002)."""

from __future__ import annotations

from typing import Literal

from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
from pydantic import Field, field_validator, model_validator

from dexonomy_core.registries import check_device_name

PROTOCOL_TIMESTEP = 0.004
"""Seconds per step of the CPU protocol (``SolverOptions.timestep``); ``segment_steps``,
``settle_steps`` and ``check_every`` count steps of this length."""


class MjwarpValidateConfig(MujocoValidateConfig):
    """Settings of ``validate:mjwarp``: every field of
    :class:`~dexonomy_plugins.validate_mujoco.config.MujocoValidateConfig` (the same protocol,
    presets and speed-ups; ``jobs``: host processes for the prechecks and starting states), and:

    Attributes:
        device: Warp device: ``"cuda"``, ``"cuda:N"`` or ``"cpu"`` (Warp's CPU device: slow, for
            tests and machines without a GPU).
        worlds: most simulated worlds in one batch; every grasp takes six (one per force
            direction) after its trajectory.
        timestep: seconds per step; a divisor of 0.004 (the protocol's step counts are scaled).
        integrator, cone, impratio, solver, iterations, ls_iterations, tolerance: MuJoCo solver
            options, the CPU validator's except ``impratio`` (MuJoCo Warp has no no-slip solver;
            why 100: docs/decisions/0006-validation-on-mujoco-warp.md).
        nconmax: contacts per world to allocate (pooled over the batch).
        njmax: constraint rows per world to allocate.
        compact_below: while the forces act, the finished worlds are dropped from the batch
            (the running ones copied into a smaller one) once they are this fraction of it
            (0: never); it changes no verdict, only the work.
        cuda_graphs: on a CUDA device, replay each step as a captured CUDA graph instead of
            launching its kernels one by one; it changes no verdict, only the time.
        Any overflow of ``nconmax`` or ``njmax`` is an error, never a silent truncation.
    """

    device: str = "cuda"
    worlds: int = Field(32768, ge=6)
    timestep: float = Field(0.004, gt=0)
    integrator: Literal["implicitfast", "euler", "implicit"] = "implicitfast"
    cone: Literal["elliptic", "pyramidal"] = "elliptic"
    impratio: float = Field(100.0, gt=0)
    solver: Literal["newton", "cg"] = "newton"
    iterations: int = Field(100, ge=1)
    ls_iterations: int = Field(50, ge=1)
    tolerance: float = Field(1e-8, ge=0)
    nconmax: int = Field(96, ge=1)
    njmax: int = Field(512, ge=1)
    compact_below: float = Field(0.5, ge=0, le=1)
    cuda_graphs: bool = True

    @field_validator("device")
    @classmethod
    def _device_name(cls, value: str) -> str:
        return check_device_name(value)

    @model_validator(mode="after")
    def _timestep_divides(self) -> MjwarpValidateConfig:
        ratio = PROTOCOL_TIMESTEP / self.timestep
        if abs(ratio - round(ratio)) > 1e-9:
            raise ValueError(f"timestep {self.timestep} does not divide the protocol's 0.004 s")
        return self

    @property
    def substeps(self) -> int:
        """Steps of ``timestep`` per step of the protocol (0.004 s)."""
        return round(PROTOCOL_TIMESTEP / self.timestep)

    def protocol(self) -> dict[str, object]:
        out = super().protocol()
        keep = (
            "timestep",
            "integrator",
            "cone",
            "impratio",
            "solver",
            "iterations",
            "ls_iterations",
            "tolerance",
        )
        out.update({k: getattr(self, k) for k in keep})
        out["noslip_iterations"] = 0
        return out
