"""Configuration of the Warp global-alignment stage (paper §IV-B, METHOD.md §2).

Every length is in metres, every angle in degrees, unless the field name says otherwise.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import model_validator

from dexonomy_core.errors import ConfigError
from dexonomy_core.stages.base import StageConfig, validate_config

DEDUP_GROUPS = ("object", "object_template")


class AlignConfig(StageConfig):
    """Knobs of the alignment stage ``align:warp`` (why each default has its value:
    docs/decisions/0004-alignment-defaults.md).

    Energy (summed over the template's contacts, as in the paper)::

        L = k_p Σ_i ||p_h,i − p_o,i||² + k_n Σ_i ||n_h,i − n_o,i||²

    with distances in metres and ``n_o`` the object's *inward* face normal at the nearest
    point, so that a perfect match has ``n_h = n_o``. The contact-match filter does not threshold
    ``L``: it judges each contact in real units (neither a sum nor a mean). At least
    ``ceil(contact_match_fraction × m)`` of a template's ``m`` contacts must be within
    ``max_contact_dist`` and ``max_contact_angle_deg``, and every contact within the looser
    ``max_contact_dist_loose`` / ``max_contact_angle_loose_deg``. With the default fraction 0.8,
    templates of up to four contacts (fingertip grasps) need every contact tight; a 15-contact
    power wrap may leave three (typically thumb and palm, which a template can only place on the
    fingers' virtual surface approximately) for the refinement to close. ``max_energy`` (sum form,
    optional) adds a threshold on ``L`` itself.

    Rotation is optimised as an unnormalised quaternion (normalised inside the energy), the
    translation in metres, and (optionally) the scale as ``log s``.

    Attributes:
        seed: added to each request's seed (a run gives every unit its own).
        device: Warp device (``cpu``, ``cuda``, ``cuda:N``); None: the run's device, else cpu.
        k_p: weight of the squared contact distance, 1/m².
        k_n: weight of the squared normal difference (dimensionless).
        palm_contact_weight: factor on both terms for contacts on the hand's palm links (the
            object goes against the palm; the fingers then close on it in the refinement).
        steps: Adam iterations.
        keep_best: hand on each sample's lowest-energy iterate (the start included) rather than
            the last.
        lr_rot: Adam step on the quaternion components (dimensionless).
        lr_trans: Adam step on the translation, metres.
        lr_scale: Adam step on log-scale.
        lr_final_ratio: the step sizes decay geometrically to this fraction of the above.
        adam_beta1, adam_beta2, adam_eps: Adam constants.
        optimize_scale: also optimise the object scale.
        scale_bounds: (min, max) metres that an optimised scale is clamped to; None = the range
            of the sampled scales (×0.8 / ×1.25 when a single scale is given).
        palm_side_min_cos: pose sanity: the object centre must lie in the palm half-space,
            ``dot(palm_normal, unit(c − palm_origin)) > palm_side_min_cos`` ...
        palm_side_near: ... or be within this distance of ``palm_origin`` (metres).
        max_contact_dist: contact-match filter: a tight contact is within this distance, metres ...
        max_contact_angle_deg: ... and its normal within this angle of the object's inward normal.
        contact_match_fraction: at least this fraction of a template's contacts (rounded up) must
            be tight; 1.0 requires every contact to be.
        max_contact_dist_loose: every contact, tight or not, within this distance, metres ...
        max_contact_angle_loose_deg: ... and this angle.
        max_contact_depth: a tight contact also lies at most this far inside the object,
            metres, along the inward normal at its nearest surface point (None: not used); for a
            fingertip template every contact must be tight, a wrap may have a few deeper ones
            (the refinement pushes them out). The distances above are unsigned: a fingertip 14
            mm deep in the object matches as well as one 14 mm in front of it.
        max_energy: optional threshold on the summed energy L (None: not used).
        skeleton_filter: run the skeleton-penetration filter (off only for ablations).
        skeleton_inside_test: also reject skeleton segments fully inside the object (winding number).
        winding_accuracy: Warp fast-winding-number accuracy (2.0 is Warp's default).
        quality: run the grasp-quality filter (the batched QP of ``dexonomy_core.quality``
            unless the stage is given its own ``quality_fn``).
        quality_threshold: grasp-quality filter: keep residual e < this value (units of the QP:
            N² with torques divided by ``quality_torque_length``; λ = 1 N total normal force).
        quality_mu: (tangential, torsional) friction coefficients for the quality QP.
        quality_backend: ``"warp"`` (on the stage's device) or ``"numpy"``.
        quality_torque_length: metres torques are divided by; None = each object's scale.
        dedup_max_per_group: farthest-point de-duplication keeps at most this many per group
            (None: no count limit).
        dedup_min_distance: ... and stops when the farthest remaining pose is closer than this
            (weighted distance, see the weights).
        dedup_w_rot: weight of the rotation angle (per radian).
        dedup_w_trans: weight of the translation distance (per metre).
        dedup_w_scale: weight of the scale difference (per metre of half-diagonal).
        dedup_group: ``"object"`` (one pool per object, as the reference) or ``"object_template"``.
    """

    device: str | None = None
    k_p: float = 1000.0
    k_n: float = 1.0
    palm_contact_weight: float = 20.0
    steps: int = 100
    keep_best: bool = True
    lr_rot: float = 1e-2
    lr_trans: float = 5e-3
    lr_scale: float = 1e-2
    lr_final_ratio: float = 0.02
    adam_beta1: float = 0.9
    adam_beta2: float = 0.999
    adam_eps: float = 1e-8
    optimize_scale: bool = False
    scale_bounds: tuple[float, float] | None = None
    palm_side_min_cos: float = 0.1
    palm_side_near: float = 0.1
    max_contact_dist: float = 0.015
    max_contact_angle_deg: float = 30.0
    contact_match_fraction: float = 0.8
    max_contact_dist_loose: float = 0.04
    max_contact_angle_loose_deg: float = 60.0
    max_contact_depth: float | None = None
    max_energy: float | None = None
    skeleton_filter: bool = True
    skeleton_inside_test: bool = True
    winding_accuracy: float = 2.0
    quality: bool = True
    quality_threshold: float = 0.01
    quality_mu: tuple[float, float] = (0.2, 0.001)
    quality_backend: str = "warp"
    quality_torque_length: float | None = None
    dedup_max_per_group: int | None = 10
    dedup_min_distance: float = 0.1
    dedup_w_rot: float = 1.0
    dedup_w_trans: float = 10.0
    dedup_w_scale: float = 10.0
    dedup_group: str = "object"

    @model_validator(mode="after")
    def _check(self) -> AlignConfig:
        positive = (
            "k_p",
            "palm_contact_weight",
            "steps",
            "lr_rot",
            "lr_trans",
            "lr_scale",
            "lr_final_ratio",
            "max_contact_dist",
        )
        for name in positive:
            if not getattr(self, name) > 0:
                raise ConfigError(
                    f"align config {name}={getattr(self, name)!r} must be > 0", "give a positive value"
                )
        if self.k_n < 0:
            raise ConfigError(f"align config k_n={self.k_n!r} must be >= 0", "give a non-negative value")
        for name in ("max_contact_angle_deg", "max_contact_angle_loose_deg"):
            if not 0 < getattr(self, name) <= 180:
                raise ConfigError(
                    f"align config {name}={getattr(self, name)!r} is not in (0, 180]",
                    "give an angle in degrees",
                )
        if not 0 < self.contact_match_fraction <= 1:
            raise ConfigError(
                f"align config contact_match_fraction={self.contact_match_fraction!r} is not in (0, 1]",
                "give the fraction of contacts that must match tightly (1.0: every contact)",
            )
        if self.max_contact_dist_loose < self.max_contact_dist:
            raise ConfigError(
                f"align config max_contact_dist_loose={self.max_contact_dist_loose!r} is below "
                f"max_contact_dist={self.max_contact_dist!r}",
                "give a loose bound at least as large as the tight one",
            )
        if self.max_contact_depth is not None and not self.max_contact_depth >= 0:
            raise ConfigError(
                f"align config max_contact_depth={self.max_contact_depth!r} must be >= 0 (metres)",
                "give a depth in metres, or null to accept contacts at any depth",
            )
        if self.dedup_group not in DEDUP_GROUPS:
            raise ConfigError(
                f"align config dedup_group={self.dedup_group!r} is unknown",
                f"use one of {', '.join(DEDUP_GROUPS)}",
            )
        if self.quality_backend not in ("warp", "numpy"):
            raise ConfigError(
                f"align config quality_backend={self.quality_backend!r} is unknown", "use warp or numpy"
            )
        if self.dedup_max_per_group is not None and self.dedup_max_per_group < 1:
            raise ConfigError("align config dedup_max_per_group must be >= 1 or None", "give a count or null")
        if self.scale_bounds is not None and not 0 < self.scale_bounds[0] <= self.scale_bounds[1]:
            raise ConfigError(
                f"align config scale_bounds={self.scale_bounds!r} is invalid", "give 0 < min <= max"
            )
        return self

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None) -> AlignConfig:
        """Build from a plain mapping (CLI / YAML); an unknown key is an error that lists the valid ones."""
        return validate_config(cls, values, "align:warp")

    def to_dict(self) -> dict[str, Any]:
        """Plain, JSON-serialisable dict (for ``summary.json``)."""
        return self.model_dump(mode="json")
