"""What a run hands every stage when it opens: :class:`RunContext`."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dexonomy_core.errors import ConfigError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.plugins import Registries
    from dexonomy_core.records import GraspTemplate, PreparedObject


@dataclass(frozen=True)
class RunContext:
    """The run a stage works for, given once to :meth:`Stage.open` before its first batch.

    Attributes:
        hand: the loaded hand every record of the run names.
        templates: the run's template library (a ``TemplateLibrary`` or any iterable of
            templates). It is live: the run adds evolved templates to it between units, so look
            templates up by name when a batch names them (:meth:`template`), not once at open.
        objects: the prepared objects of the run.
        objects_dir: the folder that holds the prepared objects (``<objects_dir>/<object id>/``).
        seed: the run's root seed (each request carries the seed of its own unit).
        device: the run's compute device (``cpu``, ``cuda``, ``cuda:N``).
        registries: the plugin registries of the run, for a stage that builds another
            registered stage (a wrapper, a fallback).
        sinks: the run's sinks (a ``dexonomy_core.logging.RunSinks``; the orchestrator puts its
            own here when it opens the stages), for a stage that logs more than its
            StageResult (the orchestrator logs every StageResult itself).
    """

    hand: LoadedHand
    templates: Iterable[GraspTemplate] = ()
    objects: tuple[PreparedObject, ...] = ()
    objects_dir: Path | None = None
    seed: int = 0
    device: str = "cpu"
    registries: Registries | None = None
    sinks: Any = None

    def template(self, name: str) -> GraspTemplate:
        """The run's template ``name`` (evolved ones included); ConfigError if it has none."""
        for t in self.templates:
            if t.name == name:
                return t
        raise ConfigError(
            f"template {name!r} is not in the run's library of hand {self.hand.name}",
            "add it to the library the run was opened with",
        )

    def object(self, object_id: str) -> PreparedObject | None:
        """The run's prepared object ``object_id`` (None if the run did not list it)."""
        return next((o for o in self.objects if o.id == object_id), None)

    def object_folder(self, object_id: str) -> Path | None:
        """Where object ``object_id`` is stored: its record's folder, else under ``objects_dir``."""
        obj = self.object(object_id)
        if obj is not None and getattr(obj, "folder", None):
            return Path(obj.folder)
        return self.objects_dir / object_id if self.objects_dir is not None else None
