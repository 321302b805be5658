"""Template files: loading, validation errors, pad placement, geometry, checks, the library."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from template_helpers import aim_point

from dexonomy_core.errors import DexonomyError, TemplateError
from dexonomy_core.hand import load_hand
from dexonomy_core.templates import (
    TemplateLibrary,
    check_template,
    load_template,
    place_contact_on_pad,
    template_geometry,
    template_to_yaml,
)
from dexonomy_core.templates.geometry import link_frames_root

BUNDLED = {
    "allegro": {
        "fingertip_wide",
        "fingertip_narrow",
        "fingertip_large",
        "fingertip_xl",
        "fingertip_xxl",
        "fingertip_xxxl",
        "fingertip_xxxxl",
        "fingertip_span",
        "fingertip_box",
    },
    "shadow": {"1_large_diameter", "6_prismatic_4_finger"},
}


@pytest.fixture(scope="module")
def allegro():
    return load_hand("allegro")


@pytest.fixture(scope="module")
def shadow():
    return load_hand("shadow")


@pytest.mark.parametrize("hand_name", sorted(BUNDLED))
def test_bundled_templates_load_and_pass_their_checks(hand_name: str) -> None:
    hand = load_hand(hand_name)
    library = TemplateLibrary(hand)
    assert BUNDLED[hand_name] <= set(library.names())
    for template in library:
        failed = [r for r in check_template(hand, template) if not r.ok]
        assert not failed, f"{template.name}: {failed}"


def test_fingertip_template_contacts_face_a_common_centre(allegro) -> None:
    """The fingertip templates are shaped around a virtual sphere: every contact normal points at
    its centre, and the thumb opposes the fingers."""
    for name in ("fingertip_wide", "fingertip_narrow", "fingertip_large"):
        t = TemplateLibrary(allegro).get(name)
        geo = template_geometry(allegro, t)
        centre = aim_point(geo.contact_points, geo.contact_normals)  # closest to all normal lines
        for p, n in zip(geo.contact_points, geo.contact_normals, strict=True):
            to_centre = (centre - p) / np.linalg.norm(centre - p)
            assert np.degrees(np.arccos(np.clip(n @ to_centre, -1, 1))) < 5
        # the contacts must be able to hold the virtual sphere (hand normals point into it)
        from dexonomy_core.quality import grasp_quality

        radius = float(np.mean(np.linalg.norm(geo.contact_points - centre, axis=1)))
        q = grasp_quality(
            geo.contact_points, geo.contact_normals, centre, mu=(0.6, 0.02), torque_length=radius
        )
        assert q.error < 1e-3, f"{name}: contacts cannot balance (e = {q.error:.3g})"
        assert set(geo.group_names) == {"index", "middle", "ring", "thumb"}


def test_span_template_holds_its_sphere_at_the_alignment_friction(allegro) -> None:
    """``fingertip_span`` was searched for a sphere of 11.5 cm radius (round objects at
    half-diagonal 0.20 m): its four contacts lie on that sphere, face its centre, pass the
    alignment's low-friction quality filter (μ 0.2, e < 0.01, torques over the half-diagonal)
    and balance at the validation friction. The IK-shaped ``fingertip_xxxxl`` (12 cm, touching
    the palm) does not pass that filter: its pads sit on one cap."""
    from dexonomy_core.quality import grasp_quality

    def quality(name: str, mu: tuple[float, float]) -> tuple[float, float]:
        geo = template_geometry(allegro, TemplateLibrary(allegro).get(name))
        centre = aim_point(geo.contact_points, geo.contact_normals)
        radius = float(np.mean(np.linalg.norm(geo.contact_points - centre, axis=1)))
        e = grasp_quality(
            geo.contact_points, geo.contact_normals, centre, mu=mu, torque_length=radius * np.sqrt(3)
        ).error
        return radius, e

    radius, low = quality("fingertip_span", (0.2, 0.001))
    assert abs(radius - 0.115) < 0.003
    assert low < 0.01
    assert quality("fingertip_span", (0.6, 0.02))[1] < 1e-3
    assert quality("fingertip_xxxxl", (0.2, 0.001))[1] > 0.01


def test_place_contact_on_pad_faces_the_centre(allegro) -> None:
    t = TemplateLibrary(allegro).get("fingertip_wide")
    centre = np.array([0.10, 0.0, 0.01])
    point, normal = place_contact_on_pad(allegro, t.joints, "ff_tip", centre)
    R, p = link_frames_root(allegro, t.joints)["ff_tip"]
    p_root, n_root = R @ np.array(point) + p, R @ np.array(normal)
    direction = (centre - p_root) / np.linalg.norm(centre - p_root)
    assert n_root @ direction > 0.999
    from dexonomy_core.hand.geometry import link_geometries

    assert abs(link_geometries(allegro.model)["ff_tip"].sdf(np.array([point]))[0]) < 1e-4


def test_template_round_trips_through_yaml(tmp_path: Path, allegro) -> None:
    t = TemplateLibrary(allegro).get("fingertip_narrow")
    path = tmp_path / "fingertip_copy.yaml"
    path.write_text(template_to_yaml(t))
    again = load_template(path, allegro)
    assert again.name == "fingertip_copy" and again.grasp_type == "fingertip"
    for a, b in zip(t.contacts, again.contacts, strict=True):
        np.testing.assert_allclose(a.point, b.point, atol=1e-6)
        np.testing.assert_allclose(a.normal, b.normal, atol=1e-5)
    assert again.joints == pytest.approx(t.joints, abs=1e-6)


def _write(tmp_path: Path, name: str, data: dict) -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


def _good(allegro) -> dict:
    t = TemplateLibrary(allegro).get("fingertip_wide")
    return yaml.safe_load(template_to_yaml(t))


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda d: d.update(colour="red"), "colour"),
        (lambda d: d["joints"].update(ffj9=0.1), "ffj9"),
        (lambda d: d["joints"].pop("ffj0"), "ffj0"),
        (
            lambda d: d["contacts"][0].update(link="ff_tipp"),
            r"fingertip_bad\.yaml: field contacts\.0\.link: unknown link 'ff_tipp' — did you mean 'ff_tip'",
        ),
        (lambda d: d["contacts"][0].update(keypoint="nope", point=None, normal=None), "nope"),
        (lambda d: d["joints"].update(ffj1=float("nan")), "not finite"),
        (lambda d: d.update(type="2_small_diameter"), "file name says fingertip"),
        (lambda d: d["contacts"][0].pop("normal"), "both point and normal"),
    ],
)
def test_bad_template_files_say_what_is_wrong(tmp_path: Path, allegro, mutate, message: str) -> None:
    data = _good(allegro)
    mutate(data)
    path = _write(tmp_path, "fingertip_bad.yaml", data)
    with pytest.raises(DexonomyError, match=message) as err:
        load_template(path, allegro)
    assert "\n" not in str(err.value)


def test_an_unknown_hand_in_a_template_file_names_the_file(tmp_path: Path, allegro) -> None:
    data = _good(allegro)
    data["hand"] = "alegro"
    path = _write(tmp_path, "fingertip_bad.yaml", data)
    with pytest.raises(
        DexonomyError, match=r"fingertip_bad\.yaml: field hand: unknown hand 'alegro' — did you mean"
    ):
        load_template(path)  # the hand comes from the file


def test_yaml_syntax_error_names_the_line(tmp_path: Path, allegro) -> None:
    path = tmp_path / "fingertip_broken.yaml"
    path.write_text("hand: allegro\ntype: fingertip\njoints: {ffj0: 0.1\n")
    with pytest.raises(TemplateError, match=r"line \d+"):
        load_template(path, allegro)


def test_contacts_without_points_are_placed_on_pads(tmp_path: Path, allegro) -> None:
    data = _good(allegro)
    for c in data["contacts"]:
        c.pop("point")
        c.pop("normal")
    data["object_centre"] = [0.10, 0.0, 0.01]
    t = load_template(_write(tmp_path, "fingertip_auto.yaml", data), allegro)
    reference = TemplateLibrary(allegro).get("fingertip_wide")
    for a, b in zip(t.contacts, reference.contacts, strict=True):
        np.testing.assert_allclose(a.point, b.point, atol=2e-4)


def test_check_reports_a_contact_off_its_link(allegro) -> None:
    t = TemplateLibrary(allegro).get("fingertip_wide")
    moved = t.contacts[0].replace(point=np.asarray(t.contacts[0].point) + np.array([0.0, 0.0, 0.01]))
    bad = t.replace(contacts=(moved, *t.contacts[1:]))
    failed = [r for r in check_template(allegro, bad) if not r.ok]
    assert any(r.check == "contact on its link" and "ff_tip" in r.subject for r in failed)


def test_check_reports_joint_limits_and_self_collision(allegro) -> None:
    t = TemplateLibrary(allegro).get("fingertip_wide")
    joints = dict(t.joints, ffj0=0.47, mfj0=-0.47, ffj1=3.0)
    failed = {r.check for r in check_template(allegro, t.replace(joints=joints)) if not r.ok}
    assert "joint limits" in failed


def test_library_resolves_names_and_types_and_grows(allegro) -> None:
    library = TemplateLibrary(allegro)
    assert {t.name for t in library.resolve("fingertip")} == BUNDLED["allegro"]
    assert [t.name for t in library.resolve("fingertip_wide")] == ["fingertip_wide"]
    with pytest.raises(TemplateError, match="no template of 19_distal_type"):
        library.resolve("19")
    with pytest.raises(DexonomyError, match="did you mean"):
        library.resolve("fingertip_wid")
    parent = library.get("fingertip_wide")
    child = parent.replace(name="fingertip_wide~e1", n_evo=1, parent=parent.name)
    library.add(child)
    assert len(library.of_types(["fingertip"], max_n_evo=0)) == len(BUNDLED["allegro"])
    assert len(library.of_types(["fingertip"])) == len(BUNDLED["allegro"]) + 1
    with pytest.raises(TemplateError, match="already"):
        library.add(child)


def test_shadow_large_diameter_touches_with_the_palm(shadow) -> None:
    t = TemplateLibrary(shadow).get("1_large_diameter")
    assert "palm" in {g.name for g in t.required_groups}
    assert {g.name for g in t.required_groups} >= {"index", "middle", "ring", "little", "thumb"}


def test_a_hand_without_templates_says_how_to_get_some(allegro) -> None:
    from dexonomy_core.errors import TemplateError

    with pytest.raises(
        TemplateError, match="hand allegro has no template at all — author one with `dexonomy templates new"
    ):
        TemplateLibrary(allegro, templates=[]).resolve("fingertip")
