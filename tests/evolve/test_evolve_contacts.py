"""evolve:contacts on the real Allegro templates: near contacts only, depth and size caps, names."""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np
import pytest
from dexonomy_plugins.evolve_contacts import dexonomy_register_stages, make_stage
from dexonomy_plugins.evolve_contacts.stage import ContactEvolver, match_contacts

from dexonomy_core.conformance import StageConformance
from dexonomy_core.errors import StageError
from dexonomy_core.records import Grasp, HandPose, MeasuredContact, StageVerdict, ValidationResult
from dexonomy_core.registries import StageRegistry


@pytest.fixture(scope="module")
def allegro():
    from dexonomy_core.hand import load_hand

    return load_hand("allegro")


@pytest.fixture()
def library(allegro):
    from dexonomy_core.templates import TemplateLibrary

    return TemplateLibrary(allegro)


def rotate_about(n: np.ndarray, degrees: float) -> np.ndarray:
    """``n`` tilted by ``degrees`` about an axis perpendicular to it."""
    axis = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    axis /= np.linalg.norm(axis)
    t = math.radians(degrees)
    return n * math.cos(t) + np.cross(axis, n) * math.sin(t) + axis * np.dot(axis, n) * (1 - math.cos(t))


def validated(
    gid: str, template, joint_names, contacts, *, success: bool = True, grasp_type: str | None = None
) -> Grasp:
    q = np.linspace(0.1, 0.9, len(joint_names))
    pose = HandPose(np.array([0, 0, 0.1, 1, 0, 0, 0.0]), q)
    val = (
        ValidationResult(gid, True)
        if success
        else ValidationResult(gid, False, reason="moved 6 cm under +z (limit 5 cm)")
    )
    return Grasp(
        id=gid,
        hand="allegro",
        object_id="box",
        object_scale=0.08,
        T_world_obj=np.array([0, 0, 0, 1, 0, 0, 0.0]),
        template=template.name,
        grasp_type=grasp_type or template.grasp_type,
        n_evo=template.n_evo,
        joint_names=tuple(joint_names),
        pregrasp=pose,
        grasp=pose,
        squeeze=pose,
        contacts=tuple(contacts),
        verdicts=(
            StageVerdict("align", "warp", True),
            StageVerdict("validate", "mujoco", success, "" if success else val.reason),
        ),
        validation=val,
    )


def measured(link: str, point, normal, distance: float = 0.0005) -> MeasuredContact:
    return MeasuredContact(
        link=link,
        point_link=np.asarray(point),
        normal_link=np.asarray(normal) / np.linalg.norm(normal),
        point_obj=np.zeros(3),
        distance=distance,
    )


def test_updates_only_contacts_with_a_near_real_contact_on_the_same_link(allegro, library) -> None:
    parent = library.get("fingertip_wide")
    ff, mf, rf, th = parent.contacts  # ff_tip, mf_tip, rf_tip, th_tip
    near = ff.point + np.array([0.0, 0.01, 0.0])
    contacts = [
        measured("ff_tip", near, rotate_about(ff.normal, 30.0)),  # 1 cm, 30°: update
        measured(
            "ff_tip", ff.point + np.array([0, 0, 0.002]), ff.normal, distance=0.006
        ),  # closer but 6 mm off the object: not real
        measured("mf_tip", mf.point + np.array([0.035, 0, 0]), mf.normal),  # 3.5 cm: too far
        measured(
            "rf_tip", rf.point + np.array([0, 0.005, 0]), rotate_about(rf.normal, 60.0)
        ),  # 60°: too steep
        measured("ff_middle", th.point, th.normal),  # another link: ignored
        measured(
            "th_tip", th.point + np.array([0.0, 0.0, 0.029]), rotate_about(th.normal, 44.0)
        ),  # just inside both limits
    ]
    g = validated("e0:1", parent, allegro.joint_names, contacts)
    stage = ContactEvolver(templates=library)
    result = stage.run([g])
    assert result.drops == [] and len(result.output) == 1
    child = result.output[0]
    assert child.name == "fingertip_wide~e1" and child.parent == "fingertip_wide" and child.n_evo == 1
    assert child.grasp_type == parent.grasp_type and child.source == "evolved:e0:1"
    assert child.required_groups == parent.required_groups
    np.testing.assert_allclose(child.qpos(allegro.joint_names), g.grasp.qpos)
    np.testing.assert_allclose(child.contacts[0].point, near)
    np.testing.assert_allclose(
        np.dot(child.contacts[0].normal, ff.normal), math.cos(math.radians(30)), atol=1e-9
    )
    assert child.contacts[1] == mf and child.contacts[2] == rf  # carried along unchanged
    np.testing.assert_allclose(child.contacts[3].point, th.point + np.array([0, 0, 0.029]))
    assert [u["updated"] for u in result.detail["updates"][child.name]] == [True, False, False, True]
    # tighter thresholds: the thumb contact (2.9 cm, 44°) is carried instead
    tight = (
        ContactEvolver({"match_radius_m": 0.02, "match_angle_deg": 40}, templates=library).run([g]).output[0]
    )
    assert tight.contacts[3] == th and tight.contacts[0].point.tolist() == pytest.approx(near.tolist())


def test_each_measured_contact_updates_one_template_contact(allegro, library) -> None:
    parent = library.get("fingertip_wide")
    ff = parent.contacts[0]
    from dexonomy_core.records import Contact

    twin = parent.replace(
        name="twin",
        contacts=(ff, Contact(link="ff_tip", point=ff.point + np.array([0, 0.004, 0]), normal=ff.normal)),
    )
    g = validated(
        "g", twin, allegro.joint_names, [measured("ff_tip", ff.point + np.array([0, 0.001, 0]), ff.normal)]
    )
    contacts, ups = match_contacts(twin, g, ContactEvolver.Config())
    assert [u.updated for u in ups] == [True, False]  # closest pair wins; the other is carried
    np.testing.assert_allclose(contacts[0].point, ff.point + np.array([0, 0.001, 0]))
    assert contacts[1] == twin.contacts[1]
    _contacts, ups = match_contacts(twin, g, ContactEvolver.Config(unique_matches=False))
    assert [u.updated for u in ups] == [True, True]


def test_depth_cap_size_cap_and_unique_names_as_the_library_grows(allegro, library) -> None:
    stage = ContactEvolver({"max_evolved": 4}, templates=library)
    parent = library.get("fingertip_narrow")
    for depth in range(1, 4):  # narrow -> ~e1 -> ~e1~e1 -> ~e1~e1~e1 (n_evo 3)
        (child,) = stage.run([validated(f"d{depth}", parent, allegro.joint_names, [])]).output
        assert child.n_evo == depth and child.parent == parent.name
        library.add(child)
        parent = child
    result = stage.run([validated("d4", parent, allegro.joint_names, [])])
    assert result.output == [] and result.drops[0].filter == "depth" and "n_evo 3" in result.drops[0].reason
    wide = library.get("fingertip_wide")
    result = stage.run([validated(f"w{i}", wide, allegro.joint_names, []) for i in range(3)])
    assert [t.name for t in result.output] == ["fingertip_wide~e1"]  # 3 evolved + 1 = max_evolved 4
    assert [d.filter for d in result.drops] == ["library_full", "library_full"]
    library.add(result.output[0])
    more = ContactEvolver(templates=library).run(
        [validated(f"x{i}", wide, allegro.joint_names, []) for i in range(2)]
    )
    assert [t.name for t in more.output] == ["fingertip_wide~e2", "fingertip_wide~e3"]


def test_drops_say_why(allegro, library) -> None:
    wide = library.get("fingertip_wide")
    batch = [
        validated("fail", wide, allegro.joint_names, [], success=False),
        validated("stranger", wide.replace(name="not_in_library"), allegro.joint_names, []),
        validated("mixed", wide, allegro.joint_names, [], grasp_type="1_large_diameter"),
    ]
    result = ContactEvolver(templates=library).run(batch)
    assert [(d.id, d.filter) for d in result.drops] == [
        ("fail", "not_success"),
        ("stranger", "unknown_template"),
        ("mixed", "type_mismatch"),
    ]
    with pytest.raises(StageError, match="bind"):
        ContactEvolver().run(batch)


def test_registered_as_evolve_contacts() -> None:
    registry = StageRegistry()
    dexonomy_register_stages(registry)
    assert isinstance(registry.get_stage("evolve", "contacts")({}), ContactEvolver)


class TestContactEvolverConformance(StageConformance):
    config: ClassVar[dict[str, float]] = {"match_radius_m": 0.03}

    def make_stage(self, config):
        from dexonomy_core.hand import load_hand
        from dexonomy_core.templates import TemplateLibrary

        return make_stage(config).bind(TemplateLibrary(load_hand("allegro")))

    def make_input(self):
        from dexonomy_core.hand import load_hand
        from dexonomy_core.templates import TemplateLibrary

        hand = load_hand("allegro")
        lib = TemplateLibrary(hand)
        wide = lib.get("fingertip_wide")
        c = wide.contacts[0]
        return [
            validated(
                "ok", wide, hand.joint_names, [measured("ff_tip", c.point + np.array([0, 0.01, 0]), c.normal)]
            ),
            validated("bad", wide, hand.joint_names, [], success=False),
        ]


def test_open_binds_the_runs_live_library(allegro, library) -> None:
    from dexonomy_core.stages import RunContext

    stage = make_stage({})
    stage.open(RunContext(hand=allegro, templates=library))
    wide = library.get("fingertip_wide")
    (child,) = stage.run([validated("p", wide, allegro.joint_names, [])]).output
    assert child.parent == "fingertip_wide" and child.n_evo == 1
    library.add(child)  # the run adds it between units: the next batch sees it as a parent
    (grandchild,) = stage.run([validated("q", child, allegro.joint_names, [])]).output
    assert grandchild.parent == child.name and grandchild.n_evo == 2
