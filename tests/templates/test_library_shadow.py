"""The Shadow template library: one template per GRASP type (issue 6 asks for all 33).

Every shipped template loads, passes ``check_template``, touches with the fingers (and palm) the
taxonomy expects except the differences listed below (each with its reason), and its contacts
can hold the virtual object it was shaped around in ``tools/templates/author_shadow.py``: the
grasp-quality error about that object's centre is below 1e-3 (mu = 0.6, torsional 0.02), every
contact lies within 5 mm of the object's surface and no link reaches more than 5 mm into it.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
from template_helpers import assert_named_by_their_types

from dexonomy_core.hand import load_hand
from dexonomy_core.quality import grasp_quality
from dexonomy_core.taxonomy import default_taxonomy
from dexonomy_core.templates import (
    TemplateLibrary,
    check_template,
    expected_contact_groups,
    template_geometry,
)

HAND = "shadow"
GOAL = 33
SCRIPT = Path(__file__).resolve().parents[2] / "tools" / "templates" / "author_shadow.py"

# Types not shipped, each with the reason (the test requires shipped + these = all 33).
NOT_SHIPPED: dict[str, str] = {}  # every type ships

# template -> {finger or "palm": why it differs from grasp_types.yaml} (report-only rows of
# ``templates check``, pinned here so a change is noticed).
_LIGHT_TOOL_PALM = (
    "palm opposition as in the taxonomy (the reference annotation has no palm contact): a handle held "
    "off the palm by the fingers alone turned or slid out under the pulls of validation (0 of 25 on YCB)"
)
DIFFERENCES: dict[str, dict[str, str]] = {
    "5_light_tool": {"palm": _LIGHT_TOOL_PALM},
    "5_light_tool_thumb_far": {"palm": _LIGHT_TOOL_PALM},
    "12_precision_disk": {
        "palm": "a precision (pad-opposition) grasp: the disk is held by the five pads and the thumb "
        "middle phalanx clear of the palm, as Feix draws it; the reference annotation adds the palm",
    },
    "18_extension_type": {
        "palm": "as in 22_parallel_extension: the plate lies under the fingers, the thumb opposes them "
        "from below (its pad cannot face the palm), so the palm stays clear",
    },
    "19_distal_type": {
        "little": "the Shadow little finger is too short to reach the tilted scissors handle that the "
        "middle and ring fingers clamp; it stays folded",
    },
    "21_tripod_variation": {
        "palm": "the ring pad cannot reach a chopstick laid through the thumb-index web (it meets the "
        "middle finger), so the stick is held by the four pads alone",
    },
    "22_parallel_extension": {
        "palm": "the board lies under the fingers flexed at the knuckles, clear of the palm: the Shadow "
        "thumb pad cannot face the palm, so it opposes the fingers from below instead",
    },
}


@pytest.fixture(scope="module")
def hand():
    return load_hand(HAND)


@pytest.fixture(scope="module")
def library(hand):
    return TemplateLibrary(hand)


@pytest.fixture(scope="module")
def author():
    """The authoring script as a module (its specs name each template's virtual object)."""
    sys.path.insert(0, str(SCRIPT.parent.parent))
    spec = importlib.util.spec_from_file_location("author_shadow", SCRIPT)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules["author_shadow"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def _typed(library) -> list:
    return [t for t in library if t.grasp_type != "fingertip" and t.n_evo == 0]


def test_the_library_covers_every_type_or_says_why_not(library) -> None:
    slugs = {t.slug for t in default_taxonomy().types}
    shipped = {t.grasp_type for t in _typed(library)}
    assert len(slugs) == GOAL
    assert shipped | set(NOT_SHIPPED) == slugs, sorted(slugs - shipped - set(NOT_SHIPPED))
    assert not shipped & set(NOT_SHIPPED)
    assert len(shipped) >= GOAL - len(NOT_SHIPPED)
    assert_named_by_their_types(_typed(library), library.names())


def test_every_template_passes_its_checks(hand, library) -> None:
    for t in library:
        failed = [r for r in check_template(hand, t) if not r.ok]
        assert not failed, f"{t.name}: {failed}"


def test_contacting_fingers_agree_with_the_taxonomy(hand, library) -> None:
    for t in _typed(library):
        expected = expected_contact_groups(hand, t.grasp_type)
        actual = {g.name for g in t.required_groups}
        differ = expected ^ actual
        assert differ == set(DIFFERENCES.get(t.name, {})), f"{t.name}: differs in {sorted(differ)}"


def test_contacts_hold_the_virtual_object_they_were_shaped_around(hand, library, author) -> None:
    specs = {s.name or s.slug: s for s in author.SPECS}
    for t in _typed(library):
        if t.name not in specs:  # authored elsewhere (tools/author_templates.py)
            continue
        spec = specs[t.name]
        geo = template_geometry(hand, t)
        shape = spec.shape
        gap = np.abs(shape.sdf(geo.contact_points))
        assert gap.max() <= 0.005, f"{t.name}: a contact is {gap.max() * 1000:.1f} mm off the object"
        centre = shape.centre_of(geo.contact_points)
        args = (geo.contact_points, geo.contact_normals, centre)
        q = grasp_quality(*args, mu=(0.6, 0.02), torque_length=shape.size())
        assert q.error < 1e-3, f"{t.name}: e = {q.error:.3g}"
        # the contact normals face the object: into it, within 30 degrees of its surface normal
        for p, n in zip(geo.contact_points, geo.contact_normals, strict=True):
            assert author._misalignment(shape, p, n) <= 30, f"{t.name}: a normal points off the object"


def test_no_link_dips_into_the_virtual_object(hand, library, author) -> None:
    specs = {s.name or s.slug: s for s in author.SPECS}
    for t in _typed(library):
        if t.name in specs:
            depth, link = author.dip_depth(hand, t.joints, specs[t.name].shape)
            assert depth <= 0.005, f"{t.name}: {link} is {depth * 1000:.1f} mm inside the object"


def test_the_script_reproduces_a_shipped_template(hand, library, author) -> None:
    """Rebuilding one spec gives the shipped file's joints (the data is what the script makes)."""
    spec = next(s for s in author.SPECS if s.slug == "9_palmar_pinch")
    rebuilt = author.build(spec, hand)
    shipped = library.get("9_palmar_pinch")
    assert rebuilt.ok
    for name, value in shipped.joints.items():
        assert abs(rebuilt.template.joints[name] - value) < 1e-4, name
