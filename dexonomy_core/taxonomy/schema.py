"""Schema of a grasp-types file (``taxonomy/grasp_types.yaml`` and any file a plugin adds).

A file holds numbered taxonomy ``types`` and un-numbered ``template_groups`` (``fingertip``).
Every model forbids unknown keys; :func:`load_types_file` turns any problem into one
:class:`~dexonomy_core.errors.TaxonomyError` line that names the file and the field.

Only pydantic and PyYAML are imported here (both light), never at CLI start-up: the CLI imports
this module inside its command functions.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from dexonomy_core.errors import TaxonomyError

Group = Literal["power", "intermediate", "precision"]
Opposition = Literal["palm", "pad", "side"]
ThumbPosition = Literal["abducted", "adducted"]
Phalanx = Literal["distal", "middle", "proximal", "metacarpal"]

GROUPS: tuple[str, ...] = get_args(Group)
FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")
"""Finger names in digit order: digit 1 is the thumb, 5 the little finger."""
PHALANGES: tuple[str, ...] = get_args(Phalanx)
RESERVED_IDS: tuple[str, ...] = (*GROUPS, "all")
"""Selector words of the resolver; no type or template group may be called that."""

_VF_PATTERN = re.compile(r"^(palm|[1-5](-[1-5])?)$")
_SLUG_PATTERN = re.compile(r"^[a-z0-9]+(_[a-z0-9]+)*$")


def snake_case(text: str) -> str:
    """``"Sphere 4-Finger"`` -> ``"sphere_4_finger"``: lower case, runs of other characters -> ``_``."""
    return re.sub(r"[^a-z0-9]+", "_", text.strip().lower()).strip("_")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class VirtualFingers(_Strict):
    """The two opposing virtual fingers of a grasp (Feix et al.'s VF1 / VF2).

    Attributes:
        vf1: ``"palm"`` or digits: ``"1"`` (thumb), ``"2"`` ... , or a range ``"2-5"``.
        vf2: same notation; ``"2-5"`` means index to little finger.
    """

    vf1: str
    vf2: str

    @field_validator("vf1", "vf2")
    @classmethod
    def _notation(cls, value: str) -> str:
        if not _VF_PATTERN.match(value):
            raise ValueError(f"{value!r} is not 'palm', a digit 1-5 or a range like '2-5'")
        if "-" in value:
            lo, hi = (int(v) for v in value.split("-"))
            if lo >= hi:
                raise ValueError(f"range {value!r} must go from a lower to a higher digit")
        return value

    def digits(self, which: Literal["vf1", "vf2"]) -> tuple[int, ...]:
        """Digits (1 = thumb ... 5 = little) of ``vf1`` or ``vf2``; empty for ``"palm"``."""
        value = getattr(self, which)
        if value == "palm":
            return ()
        lo, _, hi = value.partition("-")
        return tuple(range(int(lo), int(hi or lo) + 1))

    def __str__(self) -> str:
        return f"{self.vf1} / {self.vf2}"


class Contacts(_Strict):
    """What a grasp of this type is expected to touch the object with.

    Attributes:
        palm: whether the palm is in contact.
        thumb, index, middle, ring, little: the phalanges of that finger in contact
            (``distal``, ``middle``, ``proximal``, ``metacarpal``); empty = not in contact.
    """

    palm: bool = False
    thumb: tuple[Phalanx, ...] = ()
    index: tuple[Phalanx, ...] = ()
    middle: tuple[Phalanx, ...] = ()
    ring: tuple[Phalanx, ...] = ()
    little: tuple[Phalanx, ...] = ()

    @field_validator("thumb", "index", "middle", "ring", "little")
    @classmethod
    def _no_repeats(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        repeated = sorted({p for p in value if value.count(p) > 1})
        if repeated:
            raise ValueError(f"phalanx listed twice: {', '.join(repeated)}")
        return tuple(sorted(value, key=PHALANGES.index))

    @model_validator(mode="after")
    def _something(self) -> Contacts:
        if not self.palm and not self.fingers:
            raise ValueError("no contact at all: set palm: true or list the phalanges of a finger")
        return self

    @property
    def fingers(self) -> tuple[str, ...]:
        """Fingers in contact, in digit order (``("thumb", "index")``)."""
        return tuple(f for f in FINGERS if getattr(self, f))

    def phalanges(self, finger: str) -> tuple[str, ...]:
        """Phalanges of ``finger`` in contact (distal first)."""
        return tuple(getattr(self, finger))

    def short(self) -> str:
        """Compact summary: ``"palm T I M R L"``."""
        parts = ["palm"] if self.palm else []
        return " ".join(parts + [f[0].upper() for f in self.fingers])

    def detail(self) -> str:
        """Per-link summary in the notation of TAXONOMY.md: ``"palm, T d m, I d m p"``."""
        abbrev = {"distal": "d", "middle": "m", "proximal": "p", "metacarpal": "mc"}
        parts = ["palm"] if self.palm else []
        for f in self.fingers:
            parts.append(f"{f[0].upper()} " + " ".join(abbrev[p] for p in self.phalanges(f)))
        return ", ".join(parts)


class GraspType(_Strict):
    """One grasp type of the taxonomy, or one template group outside it (``fingertip``).

    Attributes:
        number: 1-33 for the GRASP taxonomy (a plugin may add more); None for a template group.
        slug: ``<number>_<snake_case name>`` (``17_index_finger_extension``); a template group's
            slug is its snake-case name (``fingertip``). Template files are named after it.
        name: display name (``Index Finger Extension``).
        aliases: other names the resolver accepts (``Distal`` for ``Distal Type``).
        group: power / intermediate / precision; None for a template group.
        opposition: palm / pad / side; None for a template group.
        thumb: abducted / adducted; None for a template group.
        virtual_fingers: VF1 / VF2; None for a template group.
        contacts: expected contacts (palm and phalanges per finger).
        notes: free text (why a value was chosen, dataset remarks).
    """

    number: int | None = Field(default=None, ge=1)
    slug: str
    name: str = Field(min_length=1)
    aliases: tuple[str, ...] = ()
    group: Group | None = None
    opposition: Opposition | None = None
    thumb: ThumbPosition | None = None
    virtual_fingers: VirtualFingers | None = None
    contacts: Contacts
    notes: str = ""

    @model_validator(mode="after")
    def _consistent(self) -> GraspType:
        if not _SLUG_PATTERN.match(self.slug):
            raise ValueError(f"slug {self.slug!r} must be lower-case words joined by '_'")
        if self.number is not None:
            missing = [
                f for f in ("group", "opposition", "thumb", "virtual_fingers") if getattr(self, f) is None
            ]
            if missing:
                raise ValueError(f"taxonomy type {self.slug!r} needs {', '.join(missing)}")
            expected = f"{self.number}_{snake_case(self.name)}"
            if self.slug != expected:
                raise ValueError(f"slug {self.slug!r} should be {expected!r} (<number>_<snake_case name>)")
        else:
            if self.group is not None:
                raise ValueError(
                    f"template group {self.slug!r} has group {self.group!r}: only numbered types have one"
                )
            if self.slug[0].isdigit():
                raise ValueError(f"template group slug {self.slug!r} must not start with a digit")
            if self.slug != snake_case(self.name):
                raise ValueError(f"slug {self.slug!r} should be {snake_case(self.name)!r} (snake_case name)")
        for word in (self.slug, snake_case(self.name), *(snake_case(a) for a in self.aliases)):
            if word in RESERVED_IDS:
                raise ValueError(f"{word!r} is a selector word ({', '.join(RESERVED_IDS)}); rename it")
        return self

    @property
    def in_taxonomy(self) -> bool:
        """True for a numbered taxonomy type, False for a template group such as ``fingertip``."""
        return self.number is not None

    @property
    def label(self) -> str:
        """``"17 Index Finger Extension"``, or the name alone for a template group."""
        return f"{self.number} {self.name}" if self.number is not None else self.name


class GraspTypesFile(_Strict):
    """A whole grasp-types YAML file.

    Attributes:
        schema_version: 1.
        source: citation of where the classification comes from.
        types: numbered taxonomy types.
        template_groups: un-numbered template groups (``fingertip``).
    """

    schema_version: Literal[1] = 1
    source: str = ""
    types: list[GraspType] = Field(default_factory=list)
    template_groups: list[GraspType] = Field(default_factory=list)

    @field_validator("types")
    @classmethod
    def _numbered(cls, value: list[GraspType]) -> list[GraspType]:
        for t in value:
            if t.number is None:
                raise ValueError(f"{t.slug!r} has no number: un-numbered entries go under template_groups")
        return value

    @field_validator("template_groups")
    @classmethod
    def _unnumbered(cls, value: list[GraspType]) -> list[GraspType]:
        for t in value:
            if t.number is not None:
                raise ValueError(f"{t.slug!r} has a number: numbered entries go under types")
        return value


# --------------------------------------------------------------------------- loading + error text


def load_types_file(path: Path | str) -> GraspTypesFile:
    """Read and validate one grasp-types YAML file.

    Args:
        path: the YAML file.

    Returns:
        The validated file.

    Raises:
        TaxonomyError: one line naming the file and the field (missing file, YAML syntax error,
            unknown key, missing field, bad value).
    """
    from dexonomy_core.yamlfile import read_yaml_mapping

    path = Path(path)
    data = read_yaml_mapping(
        path,
        TaxonomyError,
        what="grasp-types file",
        unreadable_fix="check the path the plugin registered with registry.add_types_file()",
        mapping_fix="give a mapping with 'types' (and 'template_groups'); see taxonomy/grasp_types.yaml",
    )
    try:
        return GraspTypesFile.model_validate(data)
    except ValidationError as exc:
        raise TaxonomyError(
            f"{path}: {_describe(exc, data)}", "fix that field (the schema is in taxonomy/README.md)"
        ) from None


def _describe(exc: ValidationError, data: Any) -> str:
    """First validation problem as ``types[16] (17_index_finger_extension).thumb: ...``."""
    errors = exc.errors(include_url=False)
    err = errors[0]
    loc = tuple(err["loc"])
    where = _loc_text(loc, data) or "(top level)"
    kind = err["type"]
    if kind == "extra_forbidden":
        allowed = _allowed_keys(loc[:-1])
        what = f"{where}: unknown key {loc[-1]!r}" + (f" (allowed: {', '.join(allowed)})" if allowed else "")
    elif kind == "missing":
        what = f"{where}: missing required field {loc[-1]!r}"
    else:
        msg = str(err["msg"]).removeprefix("Value error, ")
        shown = err.get("input")
        got = f" (got {shown!r})" if kind.startswith(("literal", "enum", "int", "bool", "string")) else ""
        what = f"{where}: {msg}{got}"
    if len(errors) > 1:
        what += f" (and {len(errors) - 1} more problem{'s' if len(errors) > 2 else ''})"
    return what


def _loc_text(loc: tuple[Any, ...], data: Any) -> str:
    out = ""
    node = data
    for i, part in enumerate(loc):
        if isinstance(part, int):
            out += f"[{part}]"
            node = node[part] if isinstance(node, list) and part < len(node) else None
            if i == 1 and isinstance(node, dict) and isinstance(node.get("slug"), str):
                out += f" ({node['slug']})"
        else:
            out += ("." if out else "") + str(part)
            node = node.get(part) if isinstance(node, dict) else None
    return out


def _allowed_keys(parent_loc: tuple[Any, ...]) -> list[str]:
    """Field names of the model at ``parent_loc`` (list indices skipped)."""
    model: type[BaseModel] | None = GraspTypesFile
    for part in parent_loc:
        if isinstance(part, int):
            continue
        field = model.model_fields.get(part) if model is not None else None
        if field is None:
            return []
        model = _model_in(field.annotation)
    return list(model.model_fields) if model is not None else []


def _model_in(annotation: Any) -> type[BaseModel] | None:
    """The BaseModel class inside ``list[X]``, ``X | None`` or ``X``, if any."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    if get_origin(annotation) is not None or get_args(annotation):
        for arg in get_args(annotation):
            found = _model_in(arg)
            if found is not None:
                return found
    return None
