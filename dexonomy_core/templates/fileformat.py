"""The template YAML schema and its conversion to :class:`~dexonomy_core.records.GraspTemplate`."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from dexonomy_core.errors import TemplateError, UnknownNameError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import GraspTemplate

TEMPLATE_SCHEMA_VERSION = 1

Vec3 = tuple[float, float, float]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class TemplateContactSpec(_Strict):
    """One contact of a template file.

    Exactly one of: ``point`` + ``normal`` (link frame, metres / unit, out of the hand), a
    ``keypoint`` of the hand description, or neither (placed on the link's pad facing the
    hand's grasp centre when the template is loaded — ``templates new`` writes the result out).
    """

    link: str
    point: Vec3 | None = None
    normal: Vec3 | None = None
    keypoint: str | None = None

    @field_validator("point", "normal")
    @classmethod
    def _finite(cls, v: Vec3 | None) -> Vec3 | None:
        if v is not None and not all(math.isfinite(x) for x in v):
            raise ValueError("must be three finite numbers")
        return v


class TemplateFile(_Strict):
    """A validated template file (see the package docstring for the layout)."""

    schema_version: Literal[1] = 1
    hand: str
    type: str = Field(description="grasp-type id; must resolve to the type of the file name")
    joint_units: Literal["rad", "deg"] = "rad"
    joints: dict[str, float]
    contacts: list[TemplateContactSpec] = Field(min_length=1)
    object_centre: Vec3 | None = Field(
        None, description="root frame, metres: centre of the virtual object; contacts without a point face it"
    )
    n_evo: int = Field(0, ge=0)
    parent: str | None = None
    notes: str = ""

    @field_validator("joints")
    @classmethod
    def _finite_joints(cls, v: dict[str, float]) -> dict[str, float]:
        bad = [k for k, x in v.items() if not math.isfinite(x)]
        if bad:
            raise ValueError(f"joint value(s) not finite: {', '.join(bad)}")
        return v


def template_file_path(name: str | Path) -> Path | None:
    """``name`` as the path of an existing template file (``.yaml`` / ``.yml``), else None (a
    library name or type id)."""
    path = Path(name)
    return path if path.suffix in (".yaml", ".yml") and path.is_file() else None


def read_template_file(path: Path) -> TemplateFile:
    """Parse and validate a template YAML; every error names the file and the field.

    Raises:
        TemplateError: unreadable file, YAML syntax error, unknown key, wrong type.
    """
    from dexonomy_core.yamlfile import read_yaml_mapping

    raw = read_yaml_mapping(
        path,
        TemplateError,
        what="template file",
        unreadable_fix="check the path",
        mapping_fix="see dexonomy_core.templates for the layout",
    )
    try:
        return TemplateFile.model_validate(raw)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(x) for x in err["loc"]) or "(top level)"
        fix = (
            "remove it (allowed keys: " + ", ".join(TemplateFile.model_fields) + ")"
            if err["type"] == "extra_forbidden"
            else "see dexonomy_core.templates for the layout"
        )
        raise TemplateError(f"{path}: field {loc}: {err['msg']}", fix) from None


def load_template(path: Path, hand: LoadedHand | None = None, *, name: str | None = None) -> GraspTemplate:
    """Read a template file into a :class:`GraspTemplate`.

    Args:
        path: the YAML file; its stem is the template name (``<slug>[_<variant>]``).
        hand: the loaded hand, needed to cross-check names, resolve keypoints and place
            contacts without a point; loaded from the file's ``hand`` when omitted.
        name: override the template name (default: the file stem).

    Raises:
        TemplateError: the file is invalid, disagrees with its name, or names unknown joints,
            links or keypoints (the message lists the valid ones).
    """
    from dexonomy_core.hand import load_hand
    from dexonomy_core.records import Contact, GraspTemplate, required_groups_from_contacts
    from dexonomy_core.taxonomy import default_taxonomy, resolve_grasp_type

    spec = read_template_file(path)
    if hand is None:
        try:
            hand = load_hand(spec.hand)
        except UnknownNameError as exc:
            raise TemplateError(f"{path}: field hand: {exc.what}", exc.fix) from None
    if hand.name != spec.hand:
        raise TemplateError(
            f"{path}: template is for hand {spec.hand!r}, not {hand.name!r}", "use the right hand"
        )
    stem = name or path.stem
    try:
        file_type = resolve_grasp_type(spec.type)
        stem_type, _variant = default_taxonomy().split_template_stem(path.stem)
    except UnknownNameError as exc:
        raise TemplateError(f"{path}: {exc.what}", exc.fix) from None
    if stem_type.slug != file_type.slug:
        raise TemplateError(
            f"{path}: field type: {spec.type!r} is {file_type.slug}, but the file name says {stem_type.slug}",
            "rename the file <slug>[_<variant>].yaml or fix the type",
        )

    valid_joints = hand.joint_names
    unknown = [j for j in spec.joints if j not in valid_joints]
    missing = [j for j in valid_joints if j not in spec.joints]
    if unknown:
        raise TemplateError(
            f"{path}: field joints: unknown joint(s) {', '.join(unknown)}",
            f"valid joints: {', '.join(valid_joints)}",
        )
    if missing:
        raise TemplateError(
            f"{path}: field joints: no angle for {', '.join(missing)}", "give every hand joint an angle"
        )
    scale = math.pi / 180.0 if spec.joint_units == "deg" else 1.0
    joints = {j: spec.joints[j] * scale for j in valid_joints}

    from dexonomy_core.templates.geometry import place_contact_on_pad

    keypoints = {k.name: k for k in hand.description.keypoints}
    bodies = set(hand.body_names)
    contacts = []
    for i, c in enumerate(spec.contacts):
        if c.link not in bodies:
            unknown_link = UnknownNameError("link", c.link, sorted(bodies - {"world"}), fix=None)
            raise TemplateError(
                f"{path}: field contacts.{i}.link: {unknown_link.what}", unknown_link.fix
            ) from None
        if c.keypoint is not None:
            if c.keypoint not in keypoints:
                valid = [k for k, v in keypoints.items() if v.link == c.link] or list(keypoints)
                raise TemplateError(
                    f"{path}: field contacts.{i}.keypoint: unknown keypoint {c.keypoint!r}",
                    f"valid on {c.link}: {', '.join(valid)}",
                )
            kp = keypoints[c.keypoint]
            if kp.link != c.link:
                raise TemplateError(
                    f"{path}: field contacts.{i}: keypoint {c.keypoint!r} is on {kp.link}, not {c.link}",
                    "fix the link or the keypoint",
                )
            contacts.append(
                Contact(
                    link=c.link,
                    point=np.asarray(kp.point, float),
                    normal=np.asarray(kp.normal, float),
                    keypoint=kp.name,
                )
            )
        elif c.point is not None and c.normal is not None:
            contacts.append(
                Contact(
                    link=c.link, point=np.asarray(c.point, float), normal=np.asarray(_unit(c.normal, path, i))
                )
            )
        elif c.point is None and c.normal is None:
            towards = None if spec.object_centre is None else np.asarray(spec.object_centre, float)
            point, normal = place_contact_on_pad(hand, joints, c.link, towards)
            contacts.append(Contact(link=c.link, point=np.asarray(point), normal=np.asarray(normal)))
        else:
            raise TemplateError(
                f"{path}: field contacts.{i}: give both point and normal, or neither", "add the missing one"
            )

    fingers = {f.name: list(f.links) for f in hand.description.fingers}
    groups = required_groups_from_contacts(contacts, fingers, list(hand.description.palm_links))
    return GraspTemplate(
        hand=hand.name,
        grasp_type=file_type.slug,
        name=stem,
        joints=joints,
        contacts=tuple(contacts),
        required_groups=groups,
        n_evo=spec.n_evo,
        parent=spec.parent,
        source=str(path),
    )


def _unit(v: Vec3, path: Path, i: int) -> list[float]:
    n = math.sqrt(sum(x * x for x in v))
    if n < 1e-9:
        raise TemplateError(f"{path}: field contacts.{i}.normal is zero", "give a direction out of the hand")
    return [x / n for x in v]


def template_to_yaml(template: GraspTemplate, *, notes: str = "") -> str:
    """The YAML text of a template (explicit points and normals, radians), for ``templates new``
    and for saving evolved templates."""
    data: dict[str, Any] = {
        "schema_version": TEMPLATE_SCHEMA_VERSION,
        "hand": template.hand,
        "type": template.grasp_type,
        "joint_units": "rad",
        "joints": {k: round(float(v), 6) for k, v in template.joints.items()},
        "contacts": [
            {
                "link": c.link,
                "point": [round(float(x), 6) for x in c.point],
                "normal": [round(float(x), 6) for x in c.normal],
            }
            for c in template.contacts
        ],
        "n_evo": template.n_evo,
    }
    if template.parent:
        data["parent"] = template.parent
    if notes:
        data["notes"] = notes
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110)
