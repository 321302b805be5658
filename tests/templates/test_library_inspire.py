"""The Inspire template library: every GRASP type its kinematics allow.

The Inspire hand has 6 actuators for 12 joints: the coupled joints follow MuJoCo equality
constraints (``q1 = c0 + c1 · q2``). Every shipped template satisfies them, loads, passes
``check_template``, touches with the fingers (and palm) the taxonomy expects — except the
differences listed below, each with its reason — and its contacts can hold an object (grasp
quality error below 1e-3 about the point their normals aim at, mu = 0.6, torsional 0.02).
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

HAND = "inspire"
MIN_TYPES = 8

# template -> {finger or "palm": why it differs from grasp_types.yaml}
_SMALL_DIAMETER_THUMB = (
    "the thumb tip closes over the fingers (the taxonomy's abducted thumb); the reference annotation "
    "has no thumb contact, and with the thumb swung aside the Inspire's grasp turned under the pulls "
    "of validation (0 of 30 validated on YCB)"
)
DIFFERENCES: dict[str, dict[str, str]] = {
    "2_small_diameter": {"thumb": _SMALL_DIAMETER_THUMB},
    "2_small_diameter_r2": {"thumb": _SMALL_DIAMETER_THUMB},
}


@pytest.fixture(scope="module")
def hand():
    return load_hand(HAND)


@pytest.fixture(scope="module")
def library(hand):
    return TemplateLibrary(hand)


def test_the_library_covers_the_goal(library) -> None:
    types = {t.grasp_type for t in library}
    assert len(types) >= MIN_TYPES, sorted(types)
    assert_named_by_their_types(library, library.names())


def test_every_template_satisfies_the_equality_constraints(hand, library) -> None:
    import mujoco

    m = hand.model
    joint_eqs = [e for e in range(m.neq) if m.eq_type[e] == mujoco.mjtEq.mjEQ_JOINT]
    assert len(joint_eqs) == 6
    for t in library:
        for e in joint_eqs:
            q1 = t.joints[m.joint(m.eq_obj1id[e]).name]
            q2 = t.joints[m.joint(m.eq_obj2id[e]).name]
            c = m.eq_data[e][:5]
            assert abs(q1 - sum(c[i] * q2**i for i in range(5))) < 1e-5, (
                t.name,
                m.joint(m.eq_obj1id[e]).name,
            )
        # and MuJoCo itself sees no violation: the equality residuals at the template pose
        data = mujoco.MjData(m)
        data.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]
        for name, value in t.joints.items():
            data.qpos[m.jnt_qposadr[m.joint(name).id]] = value
        mujoco.mj_forward(m, data)
        eq_rows = [i for i in range(data.nefc) if data.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
        assert len(eq_rows) == 6
        assert np.max(np.abs(data.efc_pos[eq_rows])) < 1e-5, t.name


def test_every_template_passes_its_checks(hand, library) -> None:
    for t in library:
        failed = [r for r in check_template(hand, t) if not r.ok]
        assert not failed, f"{t.name}: {failed}"


def test_contacting_fingers_agree_with_the_taxonomy(hand, library) -> None:
    for t in library:
        expected = expected_contact_groups(hand, t.grasp_type)
        actual = {g.name for g in t.required_groups}
        differ = expected ^ actual
        assert differ == set(DIFFERENCES.get(t.name, {})), f"{t.name}: differs in {sorted(differ)}"


def test_contacts_can_hold_the_object_they_were_shaped_around(hand, library) -> None:
    for t in library:
        geo = template_geometry(hand, t)
        centre = aim_point(geo.contact_points, geo.contact_normals)
        size = float(np.mean(np.linalg.norm(geo.contact_points - centre, axis=1)))
        q = grasp_quality(geo.contact_points, geo.contact_normals, centre, mu=(0.6, 0.02), torque_length=size)
        assert q.error < 1e-3, f"{t.name}: e = {q.error:.3g}"
