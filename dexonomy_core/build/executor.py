"""What a build executor is: something that runs a build's units and reports each as it ends.

Executors are plugins (``dexonomy_register_executors``); ``local`` and ``ray`` are built in.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

UnitWork = Callable[[dict[str, Any], str], dict[str, Any]]
"""``work(unit, dataset_dir) -> result``: a picklable top-level function that runs one unit."""


@dataclass(frozen=True)
class ExecutorOptions:
    """How to run a build's units.

    Attributes:
        jobs: units running at once (local: worker processes; ray: CPUs of an embedded Ray).
        device: the alignment device of the units (``cuda``: a unit asks its executor for a GPU).
        address: the address of a cluster to join (ray), ``None``: start one here.
        temp_dir: a folder the executor may keep its logs and temporary files in.
        retries: times a unit whose worker died is run again.
    """

    jobs: int = 1
    device: str = "cpu"
    address: str | None = None
    temp_dir: Path | None = None
    retries: int = 3


@dataclass(frozen=True)
class UnitOutcome:
    """How one unit ended: its result (``work``'s dict) or the error that stopped it."""

    unit: dict[str, Any]
    result: dict[str, Any] | None = None
    error: str = ""


@runtime_checkable
class Executor(Protocol):
    """Runs units; yields one :class:`UnitOutcome` per unit as each ends (in any order)."""

    def run(
        self, work: UnitWork, units: Sequence[dict[str, Any]], dataset_dir: str
    ) -> Iterator[UnitOutcome]: ...

    def close(self) -> None: ...
