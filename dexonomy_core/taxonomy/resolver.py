"""The taxonomy assembled from every registered grasp-types file, and THE grasp-type resolver.

Every command that takes grasp types calls :func:`resolve_grasp_types`; nothing else parses
type ids. Accepted ids (case-insensitive; ``-`` and spaces count as ``_``):

========================  ================================================================
``17`` or ``#17``         the taxonomy number
``17_index_finger_ext…``  the slug (file names of templates use it)
``Index Finger Extension`` the name, or ``index_finger_extension``, or an alias
``fingertip``             a template group outside the taxonomy
``power`` …               a group: ``power``, ``intermediate``, ``precision``
``all``                   every numbered taxonomy type (the 33), NOT the template groups
``1,2,fingertip``         several of the above, comma separated
========================  ================================================================

The result is ordered as written (a group expands in number order) and has no duplicates.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

from dexonomy_core.errors import TaxonomyError, UnknownNameError
from dexonomy_core.taxonomy.schema import GROUPS, GraspType, load_types_file, snake_case

if TYPE_CHECKING:
    from dexonomy_core.registries import TaxonomyRegistry


class UnknownGraspTypeError(UnknownNameError, TaxonomyError):
    """A grasp-type id that matches no type, group or template group."""


@dataclass(frozen=True)
class Taxonomy:
    """Every grasp type and template group contributed by the registered files.

    Attributes:
        types: numbered taxonomy types, sorted by number.
        template_groups: un-numbered template groups (``fingertip``), in registration order.
        origins: slug -> where it was defined (``"<file>: types[16]"`` plus the plugin).
        files: the files it was assembled from, in order.
    """

    types: tuple[GraspType, ...]
    template_groups: tuple[GraspType, ...]
    origins: Mapping[str, str]
    files: tuple[Path, ...] = ()
    _index: dict[str, GraspType] = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def assemble(cls, sources: Sequence[tuple[Path, str]]) -> Taxonomy:
        """Build the taxonomy from ``(file, plugin name)`` pairs.

        Raises:
            TaxonomyError: a file is invalid, or a number, slug, name or alias is defined twice
                (the message names both files).
        """
        by_number: dict[int, GraspType] = {}
        index: dict[str, GraspType] = {}
        origins: dict[str, str] = {}
        groups: list[GraspType] = []

        def claim(key: str, t: GraspType, what: str, where: str) -> None:
            other = index.get(key)
            if other is not None and other.slug != t.slug:
                raise TaxonomyError(
                    f"{what} {key!r} is defined twice (by {other.slug} in {origins[other.slug]} "
                    f"and by {t.slug} in {where})",
                    "rename one of them, or disable one plugin with DEXONOMY_DISABLE_PLUGINS",
                )
            index[key] = t

        for path, plugin in sources:
            parsed = load_types_file(path)
            for section, entries in (("types", parsed.types), ("template_groups", parsed.template_groups)):
                for i, t in enumerate(entries):
                    where = f"{path}: {section}[{i}]" + (f" (plugin {plugin})" if plugin else "")
                    if t.slug in origins:
                        raise TaxonomyError(
                            f"grasp type slug {t.slug!r} is defined twice (in {origins[t.slug]} and in {where})",
                            "rename one of them, or disable one plugin with DEXONOMY_DISABLE_PLUGINS",
                        )
                    if t.number is not None and t.number in by_number:
                        first = by_number[t.number]
                        raise TaxonomyError(
                            f"grasp type number {t.number} is defined twice ({first.slug} in "
                            f"{origins[first.slug]} and {t.slug} in {where})",
                            "give the new type a free number, or disable one plugin with DEXONOMY_DISABLE_PLUGINS",
                        )
                    origins[t.slug] = where
                    claim(t.slug, t, "slug", where)
                    claim(snake_case(t.name), t, "name", where)
                    for alias in t.aliases:
                        claim(snake_case(alias), t, "alias", where)
                    if t.number is not None:
                        by_number[t.number] = t
                    else:
                        groups.append(t)
        types = tuple(by_number[n] for n in sorted(by_number))
        return cls(types, tuple(groups), origins, tuple(p for p, _ in sources), index)

    # ------------------------------------------------------------------ look-ups

    @property
    def entries(self) -> tuple[GraspType, ...]:
        """Taxonomy types then template groups."""
        return self.types + self.template_groups

    def group(self, name: str) -> list[GraspType]:
        """The taxonomy types of group ``power`` / ``intermediate`` / ``precision``, by number."""
        return [t for t in self.types if t.group == name]

    def number_range(self) -> str:
        numbers = [t.number for t in self.types if t.number is not None]
        return f"{min(numbers)}–{max(numbers)}" if numbers else "(none)"

    def select(self, token: str) -> list[GraspType]:
        """Every type one id selects (a single type, a group, ``all``).

        Raises:
            UnknownGraspTypeError: nothing matches; the message has a did-you-mean and the
                valid forms.
        """
        raw = token.strip()
        key = snake_case(raw.removeprefix("#"))
        if key == "all":
            return list(self.types)
        if key in GROUPS:
            return self.group(key)
        if key.isdigit():
            number = int(key)
            for t in self.types:
                if t.number == number:
                    return [t]
            raise UnknownGraspTypeError(
                "grasp type",
                raw,
                self.valid_ids(),
                fix=f"taxonomy numbers run {self.number_range()}; {self.forms_hint()}",
            )
        found = self._index.get(key)
        if found is not None:
            return [found]
        hint = self._did_you_mean(key)
        raise UnknownGraspTypeError(
            "grasp type",
            raw,
            self.valid_ids(),
            fix=(f"did you mean {hint!r}? " if hint else "") + self.forms_hint(),
        )

    def valid_ids(self) -> list[str]:
        """Canonical ids: every slug, the groups and ``all``."""
        return [t.slug for t in self.entries] + [*GROUPS, "all"]

    def forms_hint(self) -> str:
        example = self.types[0] if self.types else None
        ex_num = str(example.number) if example else "1"
        ex_slug = example.slug if example else "1_large_diameter"
        ex_name = example.name if example else "Large Diameter"
        extra = ", ".join(t.slug for t in self.template_groups) or "(none)"
        return (
            f"give a number ({self.number_range()}, e.g. {ex_num}), a slug ({ex_slug}), a name "
            f"('{ex_name}'), a group ({', '.join(GROUPS)}, all) or a template group ({extra}); "
            "join several with commas; `dexonomy taxonomy` lists them"
        )

    def split_template_stem(self, stem: str) -> tuple[GraspType, str]:
        """Split a template file name into its grasp type and variant.

        Args:
            stem: file name without ``.yaml``, laid out ``<slug>[_<variant>]``
                (``"fingertip_large"``, ``"17_index_finger_extension"``).

        Returns:
            ``(grasp type, variant)``; the variant is ``""`` when there is none. The slug is the
            longest registered slug that prefixes the stem, so a variant never changes the type.

        Raises:
            UnknownGraspTypeError: no registered slug prefixes the stem.
        """
        best: GraspType | None = None
        for t in self.entries:
            if (stem == t.slug or stem.startswith(t.slug + "_")) and (
                best is None or len(t.slug) > len(best.slug)
            ):
                best = t
        if best is None:
            raise UnknownGraspTypeError(
                "template name",
                stem,
                self.valid_ids(),
                fix="name template files <slug>[_<variant>].yaml after a slug of `dexonomy taxonomy`",
            )
        return best, stem[len(best.slug) + 1 :]

    def _did_you_mean(self, key: str) -> str | None:
        words: dict[str, str] = {k: t.slug for k, t in self._index.items()}
        # also match the name part of a slug typed with a wrong number, e.g. "16_index_finger_extension"
        for t in self.types:
            words.setdefault(t.slug.split("_", 1)[1], t.slug)
        for g in (*GROUPS, "all"):
            words[g] = g
        close = difflib.get_close_matches(key, list(words), n=1, cutoff=0.6)
        if not close:
            stripped = key.split("_", 1)[1] if "_" in key and key.split("_", 1)[0].isdigit() else key
            close = difflib.get_close_matches(stripped, list(words), n=1, cutoff=0.6)
        return words[close[0]] if close else None


# --------------------------------------------------------------------------- the registered taxonomy


def registered_sources(taxonomy: TaxonomyRegistry | None = None) -> list[tuple[Path, str]]:
    """``(file, plugin)`` of every grasp-types file registered through ``dexonomy_register_taxonomy``
    (in ``taxonomy``, default: the installed plugins' registry)."""
    return [(Path(e.item), e.source) for e in _taxonomy_registry(taxonomy).types_files]


def registered_template_dirs(taxonomy: TaxonomyRegistry | None = None) -> list[tuple[Path, str]]:
    """``(folder, plugin)`` of every template folder registered through the hook (in ``taxonomy``,
    default: the installed plugins' registry)."""
    return [(Path(e.item), e.source) for e in _taxonomy_registry(taxonomy).template_dirs]


def _taxonomy_registry(given: TaxonomyRegistry | None) -> TaxonomyRegistry:
    if given is not None:
        return given
    from dexonomy_core.plugins import or_installed

    return or_installed(None).taxonomy


def load_taxonomy(sources: Iterable[Path | str | tuple[Path | str, str]]) -> Taxonomy:
    """Assemble a taxonomy from explicit files (tests, tools).

    Args:
        sources: file paths, or ``(path, plugin name)`` pairs.
    """
    pairs = [(Path(s[0]), s[1]) if isinstance(s, tuple) else (Path(s), "") for s in sources]
    return Taxonomy.assemble(pairs)


def default_taxonomy(taxonomy: TaxonomyRegistry | None = None) -> Taxonomy:
    """The taxonomy of every file registered in ``taxonomy`` (default: the installed plugins'
    registry), cached while the files are unchanged.

    Raises:
        TaxonomyError: no file is registered, or one is invalid.
    """
    sources = registered_sources(taxonomy)
    if not sources:
        raise TaxonomyError(
            "no grasp-types file is registered",
            "enable the taxonomy_grasp plugin (check DEXONOMY_DISABLE_PLUGINS) or install one that provides types",
        )
    key = tuple((str(p), src, _stamp(p)) for p, src in sources)
    return _cached(key)


def _stamp(path: Path) -> tuple[int, int]:
    try:
        st = path.stat()
    except OSError:
        return (-1, -1)
    return (st.st_mtime_ns, st.st_size)


@lru_cache(maxsize=4)
def _cached(key: tuple[tuple[str, str, tuple[int, int]], ...]) -> Taxonomy:
    return Taxonomy.assemble([(Path(p), src) for p, src, _ in key])


# --------------------------------------------------------------------------- the resolver


def resolve_grasp_types(spec: str | Iterable[str], taxonomy: Taxonomy | None = None) -> list[GraspType]:
    """Turn grasp-type ids into grasp types: the one resolver every command uses.

    Args:
        spec: ``"17"``, ``"17_index_finger_extension"``, ``"Index Finger Extension"``,
            ``"fingertip"``, ``"power"`` / ``"intermediate"`` / ``"precision"``, ``"all"`` (the
            numbered taxonomy types, without template groups), or several joined by commas
            (``"1,2,fingertip"``); or an iterable of such strings.
        taxonomy: defaults to :func:`default_taxonomy` (every registered file).

    Returns:
        The grasp types in the order given (groups expanded in number order), without duplicates.

    Raises:
        UnknownGraspTypeError: an id matches nothing (did-you-mean and the valid forms).
        TaxonomyError: the spec is empty or has an empty item.
    """
    tax = taxonomy if taxonomy is not None else default_taxonomy()
    parts = [spec] if isinstance(spec, str) else list(spec)
    tokens = [tok for part in parts for tok in part.split(",")]
    shown = ",".join(parts)
    if not tokens or all(not t.strip() for t in tokens):
        raise TaxonomyError("no grasp type given", tax.forms_hint())
    if any(not t.strip() for t in tokens):
        raise TaxonomyError(f"empty grasp-type id in {shown!r}", "remove the stray comma")
    out: list[GraspType] = []
    seen: set[str] = set()
    for tok in tokens:
        for t in tax.select(tok):
            if t.slug not in seen:
                seen.add(t.slug)
                out.append(t)
    return out


def resolve_grasp_type(grasp_id: str, taxonomy: Taxonomy | None = None) -> GraspType:
    """Resolve exactly one grasp type (a number, slug, name or template group).

    Raises:
        TaxonomyError: the id selects several types (a group, ``all`` or a list).
        UnknownGraspTypeError: the id matches nothing.
    """
    found = resolve_grasp_types(grasp_id, taxonomy)
    if len(found) != 1:
        raise TaxonomyError(
            f"{grasp_id!r} selects {len(found)} grasp types where one is needed",
            "give one number, slug, name or template group",
        )
    return found[0]
