"""The template library of one hand: the annotated templates plus those evolved at run time."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from dexonomy_core.errors import TemplateError, UnknownNameError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import GraspTemplate
    from dexonomy_core.registries import TaxonomyRegistry


def template_files(hand_name: str, taxonomy: TaxonomyRegistry | None = None) -> list[Path]:
    """Every ``<dir>/<hand>/*.yaml`` of the template folders registered in ``taxonomy`` (default:
    the installed plugins' registry), sorted."""
    from dexonomy_core.taxonomy import registered_template_dirs

    files: list[Path] = []
    for folder, _source in registered_template_dirs(taxonomy):
        sub = Path(folder) / hand_name
        if sub.is_dir():
            files.extend(sorted(sub.glob("*.yaml")))
    return files


class TemplateLibrary:
    """Templates of one hand, by name, growing while a run goes on.

    Args:
        hand: the loaded hand.
        templates: initial templates (default: every template file of the hand registered in
            ``taxonomy``, default: the installed plugins' registry).
        max_size: cap on evolved templates kept (oldest evolved ones are dropped first).
    """

    def __init__(
        self,
        hand: LoadedHand,
        templates: list[GraspTemplate] | None = None,
        max_size: int = 1024,
        *,
        taxonomy: TaxonomyRegistry | None = None,
    ) -> None:
        from dexonomy_core.templates.fileformat import load_template

        self.hand = hand
        self.max_size = max_size
        self._by_name: dict[str, GraspTemplate] = {}
        if templates is None:
            templates = [load_template(p, hand) for p in template_files(hand.name, taxonomy)]
        for t in templates:
            self.add(t)

    def add(self, template: GraspTemplate) -> None:
        """Add a template (annotated or evolved); a name already present is an error."""
        if template.hand != self.hand.name:
            raise TemplateError(
                f"template {template.name!r} is for {template.hand}, not {self.hand.name}",
                "add it to its own hand's library",
            )
        if template.name in self._by_name:
            raise TemplateError(
                f"template {template.name!r} is already in the library", "give evolved templates unique names"
            )
        self._by_name[template.name] = template
        evolved = [n for n, t in self._by_name.items() if t.n_evo > 0]
        while len(evolved) > self.max_size:
            del self._by_name[evolved.pop(0)]

    def __iter__(self) -> Iterator[GraspTemplate]:
        return iter(self._by_name.values())

    def __len__(self) -> int:
        return len(self._by_name)

    def names(self) -> list[str]:
        return list(self._by_name)

    def get(self, name: str) -> GraspTemplate:
        try:
            return self._by_name[name]
        except KeyError:
            raise UnknownNameError(f"{self.hand.name} template", name, self._by_name) from None

    def of_types(self, slugs: list[str], max_n_evo: int | None = None) -> list[GraspTemplate]:
        """Templates whose type is one of ``slugs`` (and ``n_evo <= max_n_evo`` if given)."""
        wanted = set(slugs)
        return [t for t in self if t.grasp_type in wanted and (max_n_evo is None or t.n_evo <= max_n_evo)]

    def resolve(self, name_or_type: str) -> list[GraspTemplate]:
        """A template file stem, or any grasp-type id (all templates of those types).

        Raises:
            UnknownNameError / TemplateError: neither a template name nor a type with templates.
        """
        if name_or_type in self._by_name:
            return [self._by_name[name_or_type]]
        if not self._by_name:
            raise TemplateError(
                f"hand {self.hand.name} has no template at all",
                f"author one with `dexonomy templates new --hand {self.hand.name} ...` into "
                f"<folder>/{self.hand.name}/, and register <folder> (a plugin's dexonomy_register_taxonomy: "
                "registry.add_template_dir)",
            )
        from dexonomy_core.taxonomy import resolve_grasp_types

        try:
            types = resolve_grasp_types(name_or_type)
        except UnknownNameError:
            raise UnknownNameError(
                f"{self.hand.name} template or grasp type", name_or_type, self._by_name
            ) from None
        found = self.of_types([t.slug for t in types])
        if not found:
            raise TemplateError(
                f"hand {self.hand.name} has no template of {', '.join(t.slug for t in types)}",
                f"its templates: {', '.join(self._by_name) or '(none)'}; author one with `dexonomy templates new`",
            )
        return found
