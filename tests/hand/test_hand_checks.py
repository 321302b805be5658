"""The geometric checks of ``hands check``: exact SDFs, and deliberately wrong descriptions."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dexonomy_core.hand import LoadedHand, load_hand
from dexonomy_core.hand.checks import (
    check_keypoints,
    check_simulation,
    check_skeleton_coverage,
    check_skeleton_inside,
    geometric_checks,
)
from dexonomy_core.hand.geometry import ConvexShape, LinkGeometry, link_geometries

HANDS = ("allegro", "inspire", "shadow")


@pytest.fixture(scope="module", params=HANDS)
def hand(request: pytest.FixtureRequest) -> LoadedHand:
    return load_hand(request.param)


def test_bundled_hands_pass_geometric_checks(hand: LoadedHand) -> None:
    rows = geometric_checks(hand)
    assert rows and all(r.ok for r in rows), [r for r in rows if not r.ok]


def test_steps_1000_without_warnings(hand: LoadedHand) -> None:
    rows = check_simulation(hand, steps=1000)
    assert rows[0].ok, rows[0].detail


def test_wrong_skeleton_segment_is_caught(hand: LoadedHand) -> None:
    desc = hand.description
    link, segments = next(iter(desc.skeleton.items()))
    (a, b) = segments[0]
    moved = (a, (b[0] + 0.03, b[1] + 0.03, b[2] + 0.03))  # 5 cm off: far outside any link
    bad = desc.model_copy(update={"skeleton": {**desc.skeleton, link: [moved, *segments[1:]]}})
    geoms = link_geometries(hand.model)
    rows = {r.subject: r for r in check_skeleton_inside(bad, geoms)}
    assert not rows[link].ok and "outside" in rows[link].detail
    assert all(r.ok for s, r in rows.items() if s != link)


def test_missing_skeleton_link_is_caught(hand: LoadedHand) -> None:
    desc = hand.description
    link = desc.fingers[0].links[0]
    skeleton = {k: v for k, v in desc.skeleton.items() if k != link}
    (row,) = check_skeleton_coverage(
        desc.model_copy(update={"skeleton": skeleton}), link_geometries(hand.model)
    )
    assert not row.ok and link in row.detail


def test_wrong_keypoints_are_caught(hand: LoadedHand) -> None:
    desc = hand.description
    kp = desc.keypoints[0]
    p, n = np.array(kp.point), np.array(kp.normal)
    lifted = kp.model_copy(update={"name": "lifted", "point": tuple(p + 0.005 * n)})  # 5 mm off the surface
    flipped = kp.model_copy(update={"name": "flipped", "normal": tuple(-n)})  # pointing into the link
    bad = desc.model_copy(update={"keypoints": [kp, lifted, flipped]})
    rows = {r.subject: r for r in check_keypoints(bad, link_geometries(hand.model))}
    assert rows[kp.name].ok
    assert not rows["lifted"].ok and "+5.0 mm" in rows["lifted"].detail
    assert not rows["flipped"].ok and "180°" in rows["flipped"].detail


def _box(half: np.ndarray) -> ConvexShape:
    return ConvexShape("box", "box", half, np.eye(3), np.zeros(3))


def test_box_sdf_known_values() -> None:
    box = LinkGeometry("b", [_box(np.array([0.01, 0.02, 0.03]))])
    pts = np.array([[0, 0, 0], [0.02, 0, 0], [0.02, 0.03, 0], [0, 0, 0.025]])
    np.testing.assert_allclose(box.sdf(pts), [-0.01, 0.01, np.hypot(0.01, 0.01), -0.005], atol=1e-12)
    np.testing.assert_allclose(box.gradient(np.array([[0.02, 0.0, 0.0]]))[0], [1, 0, 0], atol=1e-6)


def test_mesh_hull_sdf_matches_box_primitive() -> None:
    """A box given as a mesh (hull planes + triangles) has the box's exact signed distance."""
    from scipy.spatial import ConvexHull

    half = np.array([0.01, 0.02, 0.03])
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    hull = ConvexHull(corners)
    mesh = ConvexShape("m", "mesh", half, np.eye(3), np.zeros(3), hull.equations, corners[hull.simplices])
    rng = np.random.default_rng(0)
    pts = rng.uniform(-0.06, 0.06, size=(500, 3))
    np.testing.assert_allclose(mesh.sdf(pts), _box(half).sdf(pts), atol=1e-12)


def test_primitive_sdfs_known_values() -> None:
    eye, o = np.eye(3), np.zeros(3)
    sphere = ConvexShape("s", "sphere", np.array([0.01, 0, 0]), eye, o)
    capsule = ConvexShape("c", "capsule", np.array([0.01, 0.02, 0]), eye, o)
    cylinder = ConvexShape("y", "cylinder", np.array([0.01, 0.02, 0]), eye, o)
    p = np.array([[0.0, 0.0, 0.04], [0.03, 0.0, 0.0]])
    np.testing.assert_allclose(sphere.sdf(p), [0.03, 0.02], atol=1e-12)
    np.testing.assert_allclose(capsule.sdf(p), [0.01, 0.02], atol=1e-12)
    np.testing.assert_allclose(cylinder.sdf(p), [0.02, 0.02], atol=1e-12)
    moved = ConvexShape("s2", "sphere", np.array([0.01, 0, 0]), eye, np.array([0.0, 0.0, 0.04]))
    assert moved.sdf(np.array([[0.0, 0.0, 0.04]]))[0] == pytest.approx(-0.01)


def _cli(args: list[str]) -> int:
    from dexonomy_core.cli.app import main

    try:
        main(args)
    except SystemExit as exc:
        return int(exc.code or 0)
    return 0


def test_cli_check_passes_and_fails(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import yaml

    from dexonomy_core.hand import load_hand
    from dexonomy_core.paths import bundled_dir

    load_hand("allegro")  # without its model the test skips (conftest) instead of reading exit 1
    assert _cli(["hands", "check", "allegro"]) == 0
    assert "allegro:" in capsys.readouterr().out

    d = yaml.safe_load((bundled_dir("hands") / "allegro" / "hand.yaml").read_text())
    d["keypoints"][0]["point"] = [0.05, 0.0, -0.0475]  # 4 cm in front of the palm: not on its surface
    path = tmp_path / "hand.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    assert _cli(["hands", "check", str(path)]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and d["keypoints"][0]["name"] in out and "1 check(s) failed" in out
