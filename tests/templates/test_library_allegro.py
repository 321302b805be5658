"""The Allegro template library: fingertip templates plus every GRASP type its four fingers form.

Every shipped template loads, passes ``check_template``, touches with the fingers (and palm) the
taxonomy expects — except the differences listed below, each with its reason — and its contacts
can hold an object: the grasp-quality error about the point its contact normals aim at is below
1e-3 (mu = 0.6, torsional 0.02), which is how ``tools/templates/author_allegro.py`` accepted it.
"""

from __future__ import annotations

import numpy as np
import pytest
from template_helpers import aim_point, assert_named_by_their_types

from dexonomy_core.hand import load_hand
from dexonomy_core.quality import grasp_quality
from dexonomy_core.templates import (
    TemplateLibrary,
    check_template,
    expected_contact_groups,
    template_geometry,
)

HAND = "allegro"
MIN_TYPES = 10
FINGERTIP = {"fingertip_wide", "fingertip_narrow", "fingertip_large"}

# template -> {finger or "palm": why it differs from grasp_types.yaml}; "little" never counts
# (Allegro has none; the ring finger takes its place in the wraps).
DIFFERENCES: dict[str, dict[str, str]] = {}  # none today: every shipped template agrees


@pytest.fixture(scope="module")
def hand():
    return load_hand(HAND)


@pytest.fixture(scope="module")
def library(hand):
    return TemplateLibrary(hand)


def _typed(library) -> list:
    return [t for t in library if t.grasp_type != "fingertip"]


def test_the_library_covers_the_goal(library) -> None:
    types = {t.grasp_type for t in _typed(library)}
    assert len(types) >= MIN_TYPES, sorted(types)
    assert set(library.names()) >= FINGERTIP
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


def test_contacts_can_hold_the_object_they_were_shaped_around(hand, library) -> None:
    for t in _typed(library):
        geo = template_geometry(hand, t)
        centre = aim_point(geo.contact_points, geo.contact_normals)
        size = float(np.mean(np.linalg.norm(geo.contact_points - centre, axis=1)))
        q = grasp_quality(geo.contact_points, geo.contact_normals, centre, mu=(0.6, 0.02), torque_length=size)
        assert q.error < 1e-3, f"{t.name}: e = {q.error:.3g}"


def test_fingertip_templates_are_unchanged_in_kind(library) -> None:
    for name in FINGERTIP:
        t = library.get(name)
        assert t.grasp_type == "fingertip"
        assert {c.link for c in t.contacts} == {"ff_tip", "mf_tip", "rf_tip", "th_tip"}
