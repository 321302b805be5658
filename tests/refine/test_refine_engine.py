"""Refinement of real hands (Allegro, Shadow) against primitives in MuJoCo."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from dexonomy_plugins.refine_mujoco.cases import make_case
from dexonomy_plugins.refine_mujoco.engine import FILTERS, Refiner


def _refine(refiner: Refiner, case: Any) -> Any:
    return refiner.refine(
        case.template, case.T_world_obj, case.pieces, key=case.object_id, torque_length=case.scale
    )


def _link_distances(hand: Any, pose: Any, case: Any) -> dict[str, float]:
    """Independent measurement with coal: signed distance of every link to the object."""
    import mujoco

    from dexonomy_core.hand.collision import ConvexObject, HandCollision
    from dexonomy_core.so3 import pose_to_matrix

    m = hand.model
    d = mujoco.MjData(m)
    d.qpos[:7] = pose.root_pose
    for name, value in zip(hand.joint_names, pose.qpos, strict=True):
        d.qpos[m.joint(name).qposadr[0]] = value
    mujoco.mj_kinematics(m, d)
    hc = HandCollision.from_loaded_hand(hand)
    poses = np.tile(np.eye(4), (len(hc.link_names), 1, 1))
    for i, n in enumerate(hc.link_names):
        b = m.body(n).id
        poses[i, :3, :3] = d.xmat[b].reshape(3, 3)
        poses[i, :3, 3] = d.xpos[b]
    res = hc.signed_distance_links_object(
        poses, ConvexObject.from_pieces(case.pieces), pose_to_matrix(case.T_world_obj)
    )
    return dict(zip(res.names, res.distance.tolist(), strict=True))


def test_allegro_sphere_contacts_close_and_no_penetration(allegro: Any, allegro_refiner: Refiner) -> None:
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.003)
    before = _link_distances(allegro, _refine(allegro_refiner, case).start, case)
    out = _refine(allegro_refiner, case)
    assert out.passed, out.reason
    assert list(out.checks) == list(FILTERS) and all(out.checks.values())
    after = _link_distances(allegro, out.grasp, case)
    for group in case.template.required_groups:
        assert min(after[ln] for ln in group.links) < 0.002, group.name
    # The contacts started farther than the 2 mm tolerance: refinement moved them in.
    assert max(min(before[ln] for ln in g.links) for g in case.template.required_groups) > 0.002
    assert min(after.values()) >= -1e-4
    assert out.penetration <= 1e-4 and out.self_penetration <= 1e-3
    assert out.quality < 1e-3
    assert out.contacts and all(c.distance < 0.002 for c in out.contacts)
    assert {c.link for c in out.contacts} <= set(allegro.body_names)


def test_allegro_box_pinch_reaches_contact(allegro: Any, allegro_refiner: Refiner) -> None:
    case = make_case("allegro_pinch_box", allegro, gap_m=0.003)
    out = _refine(allegro_refiner, case)
    assert out.checks["penetration"] and out.checks["contact"], out.reason
    after = _link_distances(allegro, out.grasp, case)
    assert min(after[ln] for ln in ("ff_tip", "ff_distal")) < 0.002
    assert min(after[ln] for ln in ("th_tip", "th_distal")) < 0.002
    assert min(after.values()) >= -1e-4
    # Two fingertips on two box faces are not force closure at μ 0.6 here: the QP says so.
    assert out.filter == "quality" and "grasp-quality residual" in out.reason


def test_hand_started_inside_object_is_rejected(allegro: Any, allegro_refiner: Refiner) -> None:
    case = make_case("allegro_tripod_sphere", allegro, gap_m=-0.03)
    out = _refine(allegro_refiner, case)
    assert not out.passed
    assert out.filter == "penetration"
    assert "inside the object" in out.reason and "mm" in out.reason
    assert out.start_penetration > 0.01


def test_shallow_start_penetration_is_resolved(allegro: Any, allegro_refiner: Refiner) -> None:
    case = make_case("allegro_tripod_sphere", allegro, gap_m=-0.006)
    out = _refine(allegro_refiner, case)
    assert out.start_penetration > 0.002
    assert out.checks.get("penetration"), out.reason
    assert min(_link_distances(allegro, out.grasp, case).values()) >= -1e-4


@pytest.mark.parametrize("margin", [0.02, 0.03])
def test_pregrasp_clearance_and_squeeze_closes(allegro: Any, margin: float) -> None:
    tol = 0.001
    refiner = Refiner(allegro, {"pregrasp_margin_m": margin, "pregrasp_tolerance_m": tol})
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.003)
    out = _refine(refiner, case)
    assert out.passed, out.reason
    pre = _link_distances(allegro, out.pregrasp, case)
    assert min(pre.values()) >= margin - tol
    assert out.pregrasp_clearance >= margin - tol
    # Squeeze: every link carrying QP force moves toward (into) the object; others stay.
    grasp = _link_distances(allegro, out.grasp, case)
    squeeze = _link_distances(allegro, out.squeeze, case)
    loaded = {c.link for c in out.contacts if c.normal_force > 0.05}
    assert loaded
    for link in loaded:
        assert squeeze[link] < grasp[link] - 1e-3, link
    assert not np.allclose(out.squeeze.qpos, out.grasp.qpos)


def test_same_input_same_result(allegro: Any) -> None:
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.004)
    a = _refine(Refiner(allegro, {"seed": 3}), case)
    b = _refine(Refiner(allegro, {"seed": 3}), case)
    assert a.reason == b.reason and a.steps == b.steps
    for pa, pb in ((a.grasp, b.grasp), (a.pregrasp, b.pregrasp), (a.squeeze, b.squeeze)):
        assert pa == pb
    assert a.contacts == b.contacts


def test_shadow_tendon_hand(shadow_tendon: Any) -> None:
    import mujoco

    shadow = shadow_tendon

    # The tripod on a 2 cm sphere is borderline force closure (residual ≈ 0.002): judge the
    # mechanics here, not the threshold.
    refiner = Refiner(shadow, {"quality_threshold": 0.01})
    case = make_case("shadow_tripod_sphere", shadow, gap_m=0.003)
    out = _refine(refiner, case)
    assert out.passed, out.reason
    after = _link_distances(shadow, out.grasp, case)
    for group in case.template.required_groups:
        assert min(after[ln] for ln in group.links) < 0.002, group.name
    assert min(after.values()) >= -1e-4
    # Squeeze targets went through the 18 x 22 actuator moment matrix (tendons J1+J2) and the
    # stored squeeze pose is where those targets settle: its actuator lengths are the targets.
    scene = refiner.scene_for(case.object_id, case.pieces).scene
    assert out.squeeze_ctrl is not None and out.squeeze_ctrl.shape == (scene.model.nu,) == (18,)
    lengths = scene.actuator_targets(out.squeeze.qpos)
    m = scene.model
    lo, hi = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
    free = (out.squeeze_ctrl > lo + 1e-6) & (out.squeeze_ctrl < hi - 1e-6)
    assert np.abs(lengths[free] - out.squeeze_ctrl[free]).max() < 0.02
    tendon_acts = np.flatnonzero(m.actuator_trntype == mujoco.mjtTrn.mjTRN_TENDON)
    assert len(tendon_acts) == 4
    moved = np.abs(out.squeeze.qpos - out.grasp.qpos)
    assert moved.max() > 0.01


def test_squeeze_closes_the_contact_margin(allegro: Any) -> None:
    """With the force term off (gain 0), the squeeze targets alone bring every contact link from
    the refinement's ~1 mm margin onto the object; without the gap closing they stay off it."""
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.003)
    closed = _refine(Refiner(allegro, {"squeeze_gain": 0.0}), case)
    open_ = _refine(Refiner(allegro, {"squeeze_gain": 0.0, "squeeze_close_gaps": False}), case)
    assert closed.passed and open_.passed
    links = {c.link for c in closed.contacts}
    grasp = _link_distances(allegro, closed.grasp, case)
    shut = _link_distances(allegro, closed.squeeze, case)
    kept = _link_distances(allegro, open_.squeeze, case)
    assert min(grasp[ln] for ln in links) > 5e-4  # the margin is there at the grasp pose
    for ln in links:
        assert shut[ln] < 3e-4, (ln, shut[ln])
        assert kept[ln] > grasp[ln] - 3e-4, (ln, kept[ln])


def test_hand_hand_contacts_are_stiff_while_hand_object_contacts_keep_their_settings(
    allegro: Any, allegro_refiner: Refiner
) -> None:
    import mujoco

    cfg = allegro_refiner.config
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.0005)  # inside the 1 mm margin
    out = _refine(allegro_refiner, case)
    b = allegro_refiner.scene_for(case.object_id, case.pieces)
    m, d = b.scene.model, b.data
    hand = np.asarray(b.scene.hand_geom_ids)
    assert np.allclose(m.geom_solref[hand], cfg.self_contact_solref)
    assert np.all(m.geom_margin[hand] >= cfg.self_contact_margin_m)
    # At the start pose the fingertips are 0.5 mm from the sphere: the hand–object contacts
    # MuJoCo detects carry the object's solref (not the hand's stiff one) and the sum of the
    # two geoms' margins.
    b.scene.set_object_pose(d, case.T_world_obj)
    b.scene.set_hand(d, out.start.root_pose, out.start.qpos)
    mujoco.mj_forward(m, d)
    obj = set(np.asarray(b.scene.object_geom_ids).tolist())
    pairs = [
        d.contact[k]
        for k in range(d.ncon)
        if (int(d.contact[k].geom[0]) in obj) != (int(d.contact[k].geom[1]) in obj)
    ]
    assert pairs
    for c in pairs:
        assert np.allclose(c.solref, cfg.contact_solref, atol=1e-6)
        assert abs(c.includemargin - (cfg.contact_margin_m + cfg.self_contact_margin_m)) < 1e-9


def test_retreat_directions_back_away_from_the_palm() -> None:
    from dexonomy_plugins.refine_mujoco.engine import _retreat_directions

    out_of_palm = np.array([0.0, 0.6, 0.8])
    dirs = np.array(_retreat_directions(out_of_palm, (45.0, 90.0)))
    assert dirs.shape == (17, 3)
    np.testing.assert_allclose(np.linalg.norm(dirs, axis=1), 1.0)
    np.testing.assert_allclose(dirs[0], -out_of_palm)
    tilt = np.degrees(np.arccos(np.clip(dirs @ dirs[0], -1.0, 1.0)))
    np.testing.assert_allclose(tilt[1:9], 45.0, atol=1e-9)
    np.testing.assert_allclose(tilt[9:], 90.0, atol=1e-9)
    assert len({tuple(np.round(d, 9)) for d in dirs}) == 17


def test_relax_pushes_a_pressed_link_back_out(allegro: Any) -> None:
    """Springs stiff enough to press links through the 1 mm margin leave them inside the object
    unless the springs-off relax steps let the contacts push them back out."""
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.002)
    stiff = dict(k_normal=30000.0, k_tangent=6000.0, max_penetration_m=1.0)
    pressed = _refine(Refiner(allegro, dict(stiff, relax_outer_steps=0)), case)
    relaxed = _refine(Refiner(allegro, dict(stiff, relax_outer_steps=5)), case)
    assert pressed.penetration > 1e-3
    assert relaxed.penetration <= 1e-5
    assert min(_link_distances(allegro, relaxed.grasp, case).values()) >= -1e-4
    assert relaxed.steps > pressed.steps


def test_relax_separates_fingers_pressed_together(allegro: Any) -> None:
    """With the ring fingertip pulled onto the sphere beside the middle one, the springs press
    the two fingers into each other; the relax steps let the hand–hand contact push them apart,
    so the grasp passes the hand–hand limit of 0 (it fails it without the relax)."""
    case = make_case("allegro_quadpod_sphere", allegro, gap_m=0.003)
    pressed = _refine(Refiner(allegro, dict(relax_outer_steps=0)), case)
    assert pressed.filter == "self_penetration", pressed.reason
    assert pressed.self_penetration > 1e-5
    assert "mf_tip–rf_distal" in pressed.reason
    relaxed = _refine(Refiner(allegro, {}), case)
    assert relaxed.passed, relaxed.reason
    assert relaxed.self_penetration <= 1e-9
    assert min(_link_distances(allegro, relaxed.grasp, case).values()) >= -1e-4


def test_palm_grasp_whose_fingers_cannot_open_clear_backs_the_hand_out(shadow: Any) -> None:
    """Shadow 10_power_disk on the puck it was shaped around (tools/templates/author_shadow.py:
    4.2 cm radius, 3.6 cm thick, on the palm): with the palm staying, opening the fingers
    leaves the proximal phalanges inside the puck's face; the hand backs out instead and closes
    on the puck from there."""
    import trimesh
    from dexonomy_plugins.validate_mujoco.config import MujocoValidateConfig
    from dexonomy_plugins.validate_mujoco.engine import GraspValidator, scene_for

    from dexonomy_core.so3 import matrix_to_quat
    from dexonomy_core.templates import TemplateLibrary

    template = TemplateLibrary(shadow).get("10_power_disk")
    puck = trimesh.creation.cylinder(radius=0.042, height=0.036, sections=48)
    turn = trimesh.geometry.align_vectors([0.0, 0.0, 1.0], [0.0, 1.0, 0.0])[:3, :3]
    obj = SimpleNamespace(
        pieces=[np.asarray(puck.vertices)], T_world_obj=np.r_[0.006, -0.03, 0.096, matrix_to_quat(turn)]
    )

    def refine(fallback: bool) -> Any:
        refiner = Refiner(shadow, {"pregrasp_palm_fallback": fallback})
        return refiner.refine(template, obj.T_world_obj, obj.pieces, key="puck", torque_length=0.042)

    stayed = refine(False)
    assert stayed.filter == "pregrasp" and "(the palm stays)" in stayed.reason
    palm = set(shadow.description.palm_links)
    stuck = {
        ln: d for ln, d in _link_distances(shadow, stayed.pregrasp, obj).items() if ln not in palm and d < 0
    }
    assert any(ln.endswith("proximal") for ln in stuck), stuck

    out = refine(True)
    assert out.passed, out.reason
    assert out.grasp == stayed.grasp and out.squeeze == stayed.squeeze  # only the pre-grasp differs
    assert min(_link_distances(shadow, out.pregrasp, obj).values()) >= 0.019  # palm included
    config = MujocoValidateConfig(friction="normal")
    validator = GraspValidator(scene_for(shadow, obj.pieces, config), config)
    poses = [p.as_qpos() for p in (out.pregrasp, out.grasp, out.squeeze)]
    verdict = validator.validate(obj.T_world_obj, *poses)
    # from the backed-out pre-grasp the hand closes on the puck without penetrating or pushing
    # it (whether it then holds under the tendon-driven fingers is the validation's business)
    assert verdict.filter not in ("penetration", "self_penetration"), verdict.reason
    assert verdict.approach_displacement < 0.005


def test_root_weld_is_softer_unless_the_template_has_a_palm_contact(allegro: Any) -> None:
    """Fingertip templates get the soft weld (a finger may pull the root its last millimetres);
    a template with a palm contact keeps the stiffer one (its palm springs move the root)."""
    import mujoco
    from dexonomy_plugins.refine_mujoco.engine import ROOT_WELD

    from dexonomy_core.records.template import Contact, required_groups_from_contacts

    cfg = {"root_weld_solref": (0.05, 1.0), "palm_root_weld_solref": (0.02, 1.0)}
    refiner = Refiner(allegro, cfg)
    case = make_case("allegro_tripod_sphere", allegro, gap_m=0.003)
    palm_contact = Contact(link="palm", point=np.array([0.0, 0.0, 0.0]), normal=np.array([1.0, 0.0, 0.0]))
    contacts = (*case.template.contacts, palm_contact)
    fingers = {f.name: tuple(f.links) for f in allegro.description.fingers}
    with_palm = replace(
        case.template,
        name="tripod_with_palm",
        contacts=contacts,
        required_groups=required_groups_from_contacts(contacts, fingers, allegro.description.palm_links),
    )
    for template, expected in ((case.template, 0.05), (with_palm, 0.02)):
        refiner.refine(template, case.T_world_obj, case.pieces, key=case.object_id, torque_length=case.scale)
        m = refiner.scene_for(case.object_id, case.pieces).scene.model
        weld = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, ROOT_WELD)
        assert m.eq_solref[weld][0] == pytest.approx(expected), template.name
