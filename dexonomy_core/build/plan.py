"""A build plan: which hands, grasp types, objects, scales and seeds a dataset build covers, and
the units of work it expands into.

A unit is one (hand, grasp type, object, scale, friction, seed) over the plan's epochs: a
`dexonomy synth` run of its own, so a unit resumes, and gives the same grasps whatever executor
or number of workers runs it.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from dexonomy_core.errors import ConfigError

Friction = Literal["normal", "hard"]
DEFAULT_FRICTIONS: tuple[Friction, ...] = ("normal",)


class BuildPlan(BaseModel):
    """Everything a build covers (``PLAN.yaml``; written to ``DATASET/plan.json``).

    Attributes:
        hands: hand names (``dexonomy hands list``) or hand.yaml paths.
        types: grasp-type ids for every hand (numbers, slugs, groups, ``all``), or a mapping
            hand -> its list.
        objects: folders of prepared objects (``dexonomy objects prepare``); relative paths are
            read from the plan file's folder.
        only: only these object ids (default: every object of the folders).
        scales: object scales, metres per normalised unit (half the object diagonal).
        attempts: alignment candidates per unit, as ``synth --attempts``.
        epochs: the attempts are split over this many epochs; templates evolve in between.
        frictions: validation friction presets (``normal``, ``hard``).
        seeds: root seeds; each makes one set of units.
        evolve: grow each unit's template library from its validated grasps between epochs.
        synth: more `dexonomy synth` settings for every unit (``samples``, ``refine``, ...).
    """

    model_config = ConfigDict(extra="forbid")

    hands: list[str] = Field(min_length=1)
    types: list[str] | dict[str, list[str]]
    objects: list[str] = Field(min_length=1)
    only: list[str] | None = None
    scales: list[float] = Field(min_length=1)
    attempts: int = Field(20, ge=1)
    epochs: int = Field(1, ge=1)
    frictions: list[Friction] = Field(default_factory=lambda: list(DEFAULT_FRICTIONS), min_length=1)
    seeds: list[int] = Field(default_factory=lambda: [0], min_length=1)
    evolve: bool = True
    synth: dict[str, Any] = Field(default_factory=dict)

    @field_validator("types", mode="before")
    @classmethod
    def _types(cls, v: Any) -> Any:
        def ids(x: Any) -> list[str]:
            return [str(t) for t in (x if isinstance(x, list) else [x])]

        return {str(k): ids(x) for k, x in v.items()} if isinstance(v, dict) else ids(v)

    @field_validator("scales")
    @classmethod
    def _scales(cls, v: list[float]) -> list[float]:
        if not all(math.isfinite(s) and s > 0 for s in v):
            raise ValueError("every scale must be a positive number of metres")
        return [float(s) for s in v]

    @field_validator("synth")
    @classmethod
    def _synth(cls, v: dict[str, Any]) -> dict[str, Any]:
        owned = {"hand", "types", "objects_dir", "out", "objects", "scales", "attempts", "epochs"}
        owned |= {"friction", "seed", "evolve", "jobs"}
        clash = sorted(owned & set(v))
        if clash:
            raise ValueError(f"{', '.join(clash)} are keys of the plan itself, not of synth:")
        return v

    def types_of(self, hand: str) -> list[str]:
        """The type ids the plan asks of ``hand``."""
        if isinstance(self.types, list):
            return self.types
        if hand not in self.types:
            raise ConfigError(
                f"plan: types: no entry for hand {hand!r}",
                f"add `{hand}: [...]` under types:, or give one list for every hand",
            )
        return self.types[hand]

    def fingerprint(self) -> str:
        """A short hash of the plan: a dataset folder holds the build of one plan."""
        text = json.dumps(self.model_dump(mode="json"), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class BuildUnit:
    """One unit of work: a `dexonomy synth` run of one hand, type, object, scale, friction and
    seed (its folder, relative to the dataset: :attr:`folder`)."""

    hand: str
    grasp_type: str
    objects_dir: str
    object_id: str
    scale: float
    friction: str
    seed: int

    @property
    def folder(self) -> str:
        """The unit's run folder, relative to the dataset folder."""
        hand = Path(self.hand).stem if self.hand.endswith((".yaml", ".yml")) else self.hand
        return (
            f"units/{hand}/{self.grasp_type}/{self.object_id}/s{self.scale:g}_{self.friction}_seed{self.seed}"
        )

    @property
    def key(self) -> str:
        """Unique id of the unit in its build."""
        return self.folder.removeprefix("units/")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def load_plan(path: str | Path) -> tuple[BuildPlan, Path]:
    """Read and check a plan file; returns the plan (object folders made absolute) and its path.

    Raises:
        ConfigError: the file is missing, not YAML, or a key is wrong (names the key).
    """
    from dexonomy_core.yamlfile import read_yaml_mapping

    path = Path(path).expanduser().resolve()
    if not path.is_file():
        raise ConfigError(f"plan {path} does not exist", "give the path of a build plan YAML file")
    data = read_yaml_mapping(
        path,
        ConfigError,
        what="build plan",
        mapping_fix="write the plan as keys: hands:, types:, objects:, ...",
    )
    plan = plan_from_dict(data, where=str(path))
    folders = [str((path.parent / p).resolve()) if not Path(p).is_absolute() else p for p in plan.objects]
    return plan.model_copy(update={"objects": folders}), path


def plan_from_dict(data: dict[str, Any], where: str = "plan") -> BuildPlan:
    """A checked plan from plain data (a parsed YAML file or ``plan.json``)."""
    try:
        return BuildPlan.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err["loc"]) or "(top level)"
        msg = err["msg"].removeprefix("Value error, ")
        raise ConfigError(f"{where}: {loc}: {msg}", "see docs/build.md for the plan's keys") from None


def expand_units(plan: BuildPlan, registries: Any = None) -> list[BuildUnit]:
    """Every unit of the plan, in a fixed order (hand, type, object, scale, friction, seed).

    Raises:
        ConfigError: an object folder is missing or empty, an ``only`` id is in none of them.
        UnknownNameError / UnknownGraspTypeError: a hand or a type id is unknown.
    """
    from dexonomy_core.hand.loader import resolve_hand_path
    from dexonomy_core.objects.folder import list_prepared_objects
    from dexonomy_core.plugins import or_installed
    from dexonomy_core.taxonomy import default_taxonomy, resolve_grasp_types

    regs = or_installed(registries)
    taxonomy = default_taxonomy(regs.taxonomy)
    objects: list[tuple[str, str]] = []
    for folder in plan.objects:
        if not Path(folder).is_dir():
            raise ConfigError(f"plan: objects: {folder} is not a folder", "give folders of prepared objects")
        ids = [o.id for o in list_prepared_objects(folder)]
        if not ids:
            raise ConfigError(
                f"plan: objects: {folder} holds no prepared object",
                "prepare some with `dexonomy objects prepare`",
            )
        objects += [(folder, i) for i in ids if plan.only is None or i in plan.only]
    if plan.only is not None:
        missing = sorted(set(plan.only) - {i for _, i in objects})
        if missing:
            raise ConfigError(
                f"plan: only: {', '.join(missing)} in none of the object folders", "check the ids"
            )
    units = []
    for hand in plan.hands:
        resolve_hand_path(hand, regs.hands)  # an unknown hand is an error before any work
        for gtype in resolve_grasp_types(plan.types_of(hand), taxonomy=taxonomy):
            for folder, object_id in objects:
                for scale in plan.scales:
                    for friction in plan.frictions:
                        for seed in plan.seeds:
                            units.append(
                                BuildUnit(hand, gtype.slug, folder, object_id, scale, friction, seed)
                            )
    return units
