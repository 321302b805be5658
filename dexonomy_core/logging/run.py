"""Run metadata every sink receives when it opens: id, folder, seed, config, versions."""

from __future__ import annotations

import datetime as _dt
import functools
import secrets
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dexonomy_core.versions import versions as software_versions

DEFAULT_SAMPLE_SIZE = 256
"""Rows of an array batch a sink receives per stage run (the rest are only counted)."""


def _now_iso() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def new_run_id() -> str:
    """A sortable, unique run id: UTC time plus 6 random hex digits (``20261212T165000-a1b2c3``)."""
    return _dt.datetime.now(_dt.timezone.utc).strftime("%Y%m%dT%H%M%S") + "-" + secrets.token_hex(3)


@dataclass(frozen=True)
class RunInfo:
    """What a sink knows about the run it records.

    Attributes:
        run_id: unique id of the run (:func:`new_run_id`).
        run_dir: the run's folder; sinks write their files here.
        seed: the run's root seed.
        config: the whole configuration of the run (plain JSON types), as it can be repeated.
        log_sample_size: rows of an array batch logged per stage run (the rest only counted).
        started: UTC start time, ISO 8601.
    """

    run_id: str
    run_dir: Path
    seed: int = 0
    config: Mapping[str, Any] = field(default_factory=dict)
    log_sample_size: int = DEFAULT_SAMPLE_SIZE
    started: str = field(default_factory=_now_iso)

    def __post_init__(self) -> None:
        object.__setattr__(self, "run_dir", Path(self.run_dir))
        if self.log_sample_size < 0:
            from dexonomy_core.errors import ConfigError

            raise ConfigError(f"log_sample_size is {self.log_sample_size}", "use 0 or more")

    @classmethod
    def create(
        cls,
        run_dir: Path | str,
        *,
        seed: int = 0,
        config: Mapping[str, Any] | None = None,
        run_id: str | None = None,
        log_sample_size: int = DEFAULT_SAMPLE_SIZE,
    ) -> RunInfo:
        """A RunInfo with a fresh id; creates ``run_dir``."""
        path = Path(run_dir)
        path.mkdir(parents=True, exist_ok=True)
        return cls(run_id or new_run_id(), path, seed, dict(config or {}), log_sample_size)

    @functools.cached_property
    def versions(self) -> dict[str, str]:
        """Versions of the software the run used (gathered on first access)."""
        return dict(software_versions())

    def to_dict(self) -> dict[str, Any]:
        return {
            "run_id": self.run_id,
            "run_dir": str(self.run_dir),
            "seed": self.seed,
            "started": self.started,
            "log_sample_size": self.log_sample_size,
            "config": dict(self.config),
            "versions": self.versions,
        }
