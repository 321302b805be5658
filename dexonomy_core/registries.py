"""Small typed registries that plugins fill through the ``dexonomy_register_*`` hooks.

Names are normalised (lower case, ``-`` and spaces become ``_``); a duplicate name is an error
that names both plugins, so two plugins can never silently shadow each other.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generic, TypeVar

from dexonomy_core.errors import PluginError, UnknownNameError

T = TypeVar("T")


def normalise_name(name: str) -> str:
    """Canonical registry key: ``"Shadow-Hand"`` -> ``"shadow_hand"``."""
    return name.strip().lower().replace("-", "_").replace(" ", "_")


@dataclass(frozen=True)
class Entry(Generic[T]):
    """One registered item and the plugin that registered it."""

    name: str
    item: T
    source: str


class Registry(Generic[T]):
    """A name -> item mapping with provenance.

    Args:
        kind: what the registry holds, used in error messages (``"hand"``, ``"sink"``...).
    """

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, Entry[T]] = {}
        self.current_source = "<unknown>"

    def add(self, name: str, item: T, *, source: str | None = None) -> None:
        """Register ``item`` under ``name``; raises PluginError on a duplicate name."""
        key = normalise_name(name)
        if not key:
            raise PluginError(f"a plugin registered a {self.kind} with an empty name", "give it a name")
        src = source or self.current_source
        if key in self._entries:
            other = self._entries[key].source
            raise PluginError(
                f"{self.kind} {key!r} is registered twice (by {other} and by {src})",
                "rename one, or disable one plugin with DEXONOMY_DISABLE_PLUGINS",
            )
        self._entries[key] = Entry(key, item, src)

    def get(self, name: str) -> T:
        """The item registered under ``name``; UnknownNameError lists the valid names."""
        return self.entry(name).item

    def entry(self, name: str) -> Entry[T]:
        key = normalise_name(name)
        try:
            return self._entries[key]
        except KeyError:
            raise UnknownNameError(self.kind, name, self._entries) from None

    def names(self) -> list[str]:
        return sorted(self._entries)

    def entries(self) -> list[Entry[T]]:
        return [self._entries[k] for k in self.names()]

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and normalise_name(name) in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __len__(self) -> int:
        return len(self._entries)


# --------------------------------------------------------------------------- the hook registries


class HandRegistry(Registry[Path]):
    """Hand name -> path of its ``hand.yaml`` (validated when the hand is loaded)."""

    def __init__(self) -> None:
        super().__init__("hand")

    def add(self, name: str, item: Path | str, *, source: str | None = None) -> None:
        """Register ``name`` -> an absolute path of its hand.yaml (a relative one would depend
        on the user's working directory); the file's ``name:`` must be ``name``."""
        path = Path(item).expanduser()
        if not path.is_absolute():
            raise PluginError(
                f"hand {name!r} of plugin {source or self.current_source!r}: {item} is a relative path",
                "register an absolute one, e.g. Path(__file__).parent / 'my_hand' / 'hand.yaml'",
            )
        super().add(name, path, source=source)


class TaxonomyRegistry:
    """Grasp-type files and template folders contributed by plugins."""

    def __init__(self) -> None:
        self.types_files: list[Entry[Path]] = []
        self.template_dirs: list[Entry[Path]] = []
        self.current_source = "<unknown>"

    def add_types_file(self, path: Path | str, *, source: str | None = None) -> None:
        """Add a YAML file of grasp types (schema of ``taxonomy/grasp_types.yaml``)."""
        p = Path(path)
        self.types_files.append(Entry(p.name, p, source or self.current_source))

    def add_template_dir(self, path: Path | str, *, source: str | None = None) -> None:
        """Add a folder of templates laid out as ``<hand>/<slug>[_<variant>].yaml``."""
        p = Path(path)
        self.template_dirs.append(Entry(p.name, p, source or self.current_source))


STAGE_KINDS = ("align", "refine", "validate", "evolve")

DEVICE_FAMILIES = ("cpu", "cuda")
"""Device families a stage can be the default on (``cuda:1`` is of family ``cuda``)."""


def check_device_name(value: str) -> str:
    """``value`` if it names a device (``cpu``, ``cuda``, ``cuda:N``); ValueError otherwise (a
    pydantic field validator: ``Annotated[str, AfterValidator(check_device_name)]``)."""
    import re

    if not re.fullmatch(r"cpu|cuda(:\d+)?", value):
        raise ValueError(f"device {value!r} is not cpu, cuda or cuda:N (a GPU is 'cuda')")
    return value


STAGE_OPTIONS = {
    "align": "--aligner",
    "refine": "--refiner",
    "validate": "--validator",
    "evolve": "--evolver",
}
"""The ``dexonomy synth`` option that names the stage of each kind."""


class StageRegistry(Registry[Callable[[Mapping[str, Any]], Any]]):
    """``kind:name`` -> stage factory ``factory(config) -> Stage``, and for each device family
    (``cpu``, ``cuda``) the stage of each kind a run uses when it names none."""

    kinds = STAGE_KINDS

    def __init__(self) -> None:
        super().__init__("stage")
        self._defaults: dict[tuple[str, str], list[str]] = {}

    def add(  # type: ignore[override]
        self,
        kind: str,
        name: str,
        factory: Callable[[Mapping[str, Any]], Any],
        *,
        default_for: Sequence[str] = (),
        source: str | None = None,
    ) -> None:
        """Register a stage; ``default_for`` names the device families (``cpu``, ``cuda``) on
        which it is the stage of its kind a run uses when it names none."""
        if kind not in self.kinds:
            raise PluginError(
                f"stage kind {kind!r} is not one of {', '.join(self.kinds)}", "register under a known kind"
            )
        key = f"{kind}:{normalise_name(name)}"
        super().add(key, factory, source=source)
        for family in default_for:
            if family not in DEVICE_FAMILIES:
                raise PluginError(
                    f"stage {key} is registered as default for {family!r}",
                    f"use device families: {', '.join(DEVICE_FAMILIES)}",
                )
            self._defaults.setdefault((kind, family), []).append(normalise_name(name))

    def get_stage(self, kind: str, name: str) -> Callable[[Mapping[str, Any]], Any]:
        key = f"{kind}:{normalise_name(name)}"
        if key not in self:
            valid = [n.split(":", 1)[1] for n in self.names() if n.startswith(kind + ":")]
            raise UnknownNameError(f"{kind} stage", name, valid)
        return self.get(key)

    def default_name(self, kind: str, device: str) -> str:
        """The stage of ``kind`` a run on ``device`` (``cpu``, ``cuda``, ``cuda:1``) uses when it
        names none: the one registered ``default_for`` the device's family (on ``cuda``,
        else the ``cpu`` one).

        Raises:
            PluginError: no stage, or two stages from different plugins, claim that default.
        """
        family = device.split(":", 1)[0]
        for fam in dict.fromkeys((family, "cpu")):
            names = self._defaults.get((kind, fam), [])
            if len(names) > 1:
                raise PluginError(
                    f"{kind} stages {', '.join(names)} are each registered as the default on {fam}",
                    f"name one with {STAGE_OPTIONS[kind]}, or disable one plugin with DEXONOMY_DISABLE_PLUGINS",
                )
            if names:
                return names[0]
        valid = [n.split(":", 1)[1] for n in self.names() if n.startswith(kind + ":")]
        raise PluginError(
            f"no {kind} stage is registered as the default on {family}",
            f"name one with {STAGE_OPTIONS[kind]} ({', '.join(valid) or 'none is registered'})",
        )


class SinkRegistry(Registry[Callable[..., Any]]):
    """Sink name -> factory ``factory(run: RunInfo) -> Sink``."""

    def __init__(self) -> None:
        super().__init__("sink")


class GraspReaderRegistry(Registry[Any]):
    """Grasp-file format name -> reader (:class:`dexonomy_core.validation.GraspReader`): turns
    grasp files of another tool into records the validate stage judges."""

    def __init__(self) -> None:
        super().__init__("grasp reader")


class ExporterRegistry(Registry[Callable[..., Any]]):
    """Export format name -> exporter (:class:`dexonomy_core.export.Exporter`): writes a run's
    grasps in another tool's format."""

    def __init__(self) -> None:
        super().__init__("export format")


class ExecutorRegistry(Registry[Callable[..., Any]]):
    """Build executor name -> factory ``factory(options) -> executor``
    (:class:`dexonomy_core.build.executor.Executor`): runs a build's units somewhere."""

    def __init__(self) -> None:
        super().__init__("build executor")


@dataclass(frozen=True)
class CheckResult:
    """One row of ``dexonomy hands check``.

    Attributes:
        check: short name of the check (``"skeleton inside links"``).
        ok: whether it passed.
        detail: what was measured, with units (``"max 1.2 mm outside (limit 2 mm)"``).
        subject: what was checked (a link, keypoint or segment name), empty for the hand.
    """

    check: str
    ok: bool
    detail: str = ""
    subject: str = ""
