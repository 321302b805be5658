"""coal signed distances: known answers on primitives, and real hands cross-checked with MuJoCo.

MuJoCo's ``mj_geomDistance`` (convex hulls for meshes, true penetration depth) is the reference
for hand links; boxes, capsules and spheres with distances worked out by hand are the rest.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dexonomy_core.errors import ObjectError, UnknownNameError

mujoco = pytest.importorskip("mujoco")
pytest.importorskip("coal")
pytest.importorskip("pinocchio")

from dexonomy_core.hand.collision import (  # noqa: E402
    ConvexObject,
    HandCollision,
    signed_distance_segments_object,
)
from dexonomy_core.hand.kinematics import HandKinematics  # noqa: E402

H = 0.05  # half side of the test cube, metres


def cube(half: float = H, centre: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """(8, 3) corners of an axis-aligned cube."""
    return np.array([[x, y, z] for x in (-half, half) for y in (-half, half) for z in (-half, half)]) + centre


def _registered_hands() -> list[str]:
    try:
        from dexonomy_core.plugins import registries

        return list(registries().hands.names())
    except Exception:  # no hand registry yet: only the raw Menagerie case runs
        return []


HAND_CASES = [*_registered_hands(), "menagerie:leap_hand"]


def menagerie_with_freejoint(robot: str, out_dir: Path) -> Path:
    """Menagerie ``robot`` right hand with a free joint on its top body, saved as MJCF."""
    mujoco_menagerie = pytest.importorskip("mujoco_menagerie")
    try:
        source = Path(mujoco_menagerie.get(robot).xml("right_hand"))
    except Exception as exc:
        pytest.skip(f"Menagerie {robot} not available: {exc}")
    spec = mujoco.MjSpec.from_file(str(source))
    spec.meshdir = str((source.parent / spec.meshdir).resolve())
    spec.worldbody.bodies[0].add_freejoint()
    spec.compile()
    path = out_dir / f"{robot}.xml"
    path.write_text(spec.to_xml())
    return path


class Hand:
    """A hand under test: kinematics, collision geometry and the MuJoCo spec to extend."""

    def __init__(self, kin: HandKinematics, coll: HandCollision, spec: object) -> None:
        self.kin, self.coll, self.spec = kin, coll, spec
        self.identity = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])

    def q_zero(self) -> np.ndarray:
        return np.clip(np.zeros(self.kin.n_joints), self.kin.lower, self.kin.upper)

    def finger_of(self, link: str) -> str:
        """The root's child body whose subtree holds ``link`` (the root itself for the palm)."""
        model = self.kin.mj_model
        b = model.body(link).id
        root = model.body(self.kin.root_body).id
        if b == root:
            return self.kin.root_body
        while int(model.body_parentid[b]) != root:
            b = int(model.body_parentid[b])
        return str(model.body(b).name)


@pytest.fixture(scope="module", params=HAND_CASES)
def hand(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Hand:
    name = request.param
    if name.startswith("menagerie:"):
        path = menagerie_with_freejoint(name.split(":", 1)[1], tmp_path_factory.mktemp("mjcf"))
        kin = HandKinematics(path)
        return Hand(kin, HandCollision(kin.mj_model, kin.link_names), mujoco.MjSpec.from_file(str(path)))
    from dexonomy_core.hand import load_hand

    loaded = load_hand(name)
    kin = HandKinematics.from_loaded_hand(loaded)
    return Hand(kin, HandCollision.from_loaded_hand(loaded, kin.link_names), loaded.spec)


# ---------------------------------------------------------------------------------------------
# Known answers
# ---------------------------------------------------------------------------------------------


def test_capsule_at_known_distance_from_box() -> None:
    box = ConvexObject.from_pieces([cube()])
    seg = np.array([[[0.1, -0.02, 0.0], [0.1, 0.02, 0.0]]])  # parallel to the +x face
    res = signed_distance_segments_object(seg, 0.01, box)
    assert res.distance.shape == (1,)
    assert res.distance[0] == pytest.approx(0.1 - H - 0.01, abs=1e-9)
    assert res.point_object[0, 0] == pytest.approx(H, abs=1e-9)
    assert res.point_hand[0, 0] == pytest.approx(0.09, abs=1e-9)
    # witness points are the distance apart
    assert np.linalg.norm(res.point_hand[0] - res.point_object[0]) == pytest.approx(res.distance[0], abs=1e-9)
    # the same capsule seen diagonally off an edge: distance to the edge line minus the radius
    seg_edge = np.array([[[0.1, 0.1, -0.01], [0.1, 0.1, 0.01]]])
    d_edge = signed_distance_segments_object(seg_edge, 0.01, box).distance[0]
    assert d_edge == pytest.approx(np.hypot(0.1 - H, 0.1 - H) - 0.01, abs=1e-9)


def test_known_penetration_depths() -> None:
    box = ConvexObject.from_pieces([cube()])
    # capsule whose surface reaches 5 mm into the +x face
    seg = np.array([[0.055, -0.02, 0.0], [0.055, 0.02, 0.0]])
    assert signed_distance_segments_object(seg[None], 0.01, box).distance[0] == pytest.approx(
        -0.005, abs=1e-9
    )
    # bare segment (radius 0) poking 1 cm into the box along x: pushing it out along x is cheapest
    poke = np.array([[0.04, 0.0, 0.0], [0.2, 0.0, 0.0]])
    assert signed_distance_segments_object(poke[None], 0.0, box).distance[0] == pytest.approx(-0.01, abs=1e-9)
    # bare segment clear of the box by 2 cm
    clear = np.array([[0.07, -0.01, 0.0], [0.07, 0.01, 0.0]])
    assert signed_distance_segments_object(clear[None], 0.0, box).distance[0] == pytest.approx(0.02, abs=1e-9)


def test_sphere_inside_a_box() -> None:
    box = ConvexObject.from_pieces([cube()])
    # a zero-length segment with a radius is a sphere; centre 3 cm from the nearest (+x) face
    sphere = np.array([[[0.02, 0.0, 0.0], [0.02, 0.0, 0.0]]])
    res = signed_distance_segments_object(sphere, 0.01, box)
    assert res.distance[0] == pytest.approx(-(H - 0.02) - 0.01, abs=1e-9)
    assert res.point_object[0, 0] == pytest.approx(H, abs=1e-9)


def test_object_pose_scale_pieces_and_meshes() -> None:
    trimesh = pytest.importorskip("trimesh")
    seg = np.array([[[0.0, 0.0, 0.3], [0.0, 0.0, 0.4]]])
    T = np.eye(4)
    T[:3, 3] = [0.0, 0.0, 0.1]
    # scale 2 about the object origin: half side 0.1, then moved up by 0.1 -> top face at z = 0.2
    scaled = ConvexObject.from_pieces([cube()], scale=2.0)
    assert signed_distance_segments_object(seg, 0.0, scaled, T).distance[0] == pytest.approx(0.1, abs=1e-9)
    # a rotated pose: the cube turned 45 degrees about x puts an edge at z = 0.1 * sqrt(2) + 0.1
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    T_rot = T.copy()
    T_rot[:3, :3] = [[1, 0, 0], [0, c, -s], [0, s, c]]
    d_rot = signed_distance_segments_object(seg, 0.0, scaled, T_rot).distance[0]
    assert d_rot == pytest.approx(0.3 - 0.1 - 0.1 * np.sqrt(2), abs=1e-9)
    # two pieces: the minimum over pieces; a trimesh mesh works like its vertex array
    far = cube(0.02, (0.0, 0.0, -1.0))
    near = trimesh.creation.box(extents=(0.1, 0.1, 0.1))
    two = ConvexObject.from_pieces([far, near])
    assert len(two) == 2
    assert signed_distance_segments_object(seg, 0.0, two).distance[0] == pytest.approx(0.3 - H, abs=1e-9)
    # batches keep their leading shape; radius per segment
    batch = np.broadcast_to(seg, (2, 3, 2, 3))
    radii = np.array([0.0, 0.01, 0.02])
    res = signed_distance_segments_object(batch, radii, two)
    assert res.distance.shape == (2, 3) and res.point_hand.shape == (2, 3, 3)
    np.testing.assert_allclose(res.distance[1], 0.3 - H - radii, atol=1e-9)
    # cutoff: pairs clearly beyond it are not computed
    res_cut = signed_distance_segments_object(seg, 0.0, two, cutoff=0.1)
    assert res_cut.distance[0] == np.inf and np.isnan(res_cut.point_hand[0]).all()
    res_keep = signed_distance_segments_object(seg, 0.0, two, cutoff=0.3)
    assert res_keep.distance[0] == pytest.approx(0.3 - H, abs=1e-9)


def test_bad_objects_are_reported() -> None:
    with pytest.raises(ObjectError, match="no convex pieces"):
        ConvexObject.from_pieces([])
    with pytest.raises(ObjectError, match="piece 0 has vertices of shape"):
        ConvexObject.from_pieces([np.zeros((3, 3))])
    with pytest.raises(ObjectError, match="scale"):
        ConvexObject.from_pieces([cube()], scale=0.0)
    with pytest.raises(ValueError, match="radii >= 0"):
        signed_distance_segments_object(np.zeros((1, 2, 3)), -1.0, ConvexObject.from_pieces([cube()]))


# ---------------------------------------------------------------------------------------------
# Real hands
# ---------------------------------------------------------------------------------------------


def _mujoco_link_distances(hand: Hand, q: np.ndarray, T_obj: np.ndarray, half: float) -> dict[str, float]:
    """Per link, MuJoCo's mj_geomDistance of its collision geoms to a cube at ``T_obj``.

    The cube is a *mesh* geom: MuJoCo then collides it by GJK/EPA (true penetration depth) with
    every hand geom; its analytic box colliders report other depths for deep overlaps.
    """
    spec = hand.spec.copy()  # type: ignore[attr-defined]
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, T_obj[:3, :3].ravel())
    spec.add_mesh(name="test_cube", uservert=cube(half).ravel().tolist())
    body = spec.worldbody.add_body(name="test_object", pos=T_obj[:3, 3], quat=quat)
    body.add_geom(name="test_box", type=mujoco.mjtGeom.mjGEOM_MESH, meshname="test_cube")
    model = spec.compile()
    data = mujoco.MjData(model)
    hand.kin.fill_mujoco_qpos(data.qpos, q, hand.identity)  # the added body has no joint: same layout
    mujoco.mj_forward(model, data)
    box = model.geom("test_box").id
    out = {}
    for name in hand.coll.link_names:
        b = model.body(name).id
        geoms = range(int(model.body_geomadr[b]), int(model.body_geomadr[b] + model.body_geomnum[b]))
        ds = [
            mujoco.mj_geomDistance(model, data, g, box, 10.0, None)
            for g in geoms
            if model.geom_contype[g] or model.geom_conaffinity[g]
        ]
        if ds:
            out[name] = min(ds)
    return out


def test_link_moved_into_an_object_matches_mujoco(hand: Hand) -> None:
    q = hand.q_zero()
    poses = hand.kin.link_poses(q)
    # a 2 cm cube centred on the first collision geom of the last link that has one (a fingertip)
    target = [n for n in hand.kin.link_names if hand.coll.geoms[n]][-1]
    T_obj = np.eye(4)
    T_link = poses[0, hand.kin.link_index([target])[0]]
    T_obj[:3, 3] = (T_link @ hand.coll.geoms[target].shapes[0].T_link_geom)[:3, 3]
    obj = ConvexObject.from_pieces([cube(0.01)])
    res = hand.coll.signed_distance_links_object(poses, obj, T_obj)
    assert res.distance.shape == (1, len(res.names))
    ours = dict(zip(res.names, res.distance[0], strict=True))
    assert ours[target] < -1e-3, f"{target} should be inside the cube"
    ref = _mujoco_link_distances(hand, q, T_obj, 0.01)
    assert set(ref) == set(ours)
    worst = max(abs(ours[n] - ref[n]) for n in ref)
    assert worst < 1e-6, worst
    # witness points: on the object they lie on the cube surface (or inside when penetrating)
    i = res.names.index(target)
    assert np.abs(res.point_object[0, i] - T_obj[:3, 3]).max() <= 0.01 + 1e-9
    # the object far away: every link clear, and a cutoff skips them all
    T_far = T_obj.copy()
    T_far[:3, 3] += [0.0, 0.0, 1.0]
    far = hand.coll.signed_distance_links_object(poses, obj, T_far)
    assert (far.distance > 0.5).all()
    assert np.isinf(hand.coll.signed_distance_links_object(poses, obj, T_far, cutoff=0.05).distance).all()


def test_skeleton_segments_follow_the_kinematics(hand: Hand) -> None:
    """Segments mapped with HandKinematics.points, radius 0, against a cube at a known offset."""
    kin = hand.kin
    link = kin.link_names[-1]
    ends = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.01]])
    q = kin.sample_q(3, 5)
    seg_world = kin.points(q, [link, link], ends).reshape(3, 1, 2, 3)
    # a cube 5 cm beside the segment's first end; the reference is a dense point-to-box scan
    obj = ConvexObject.from_pieces([cube(0.01)])
    T = np.broadcast_to(np.eye(4), (3, 4, 4)).copy()
    T[:, :3, 3] = seg_world[:, 0, 0] + [0.05, 0.0, 0.0]
    res = signed_distance_segments_object(seg_world, 0.0, obj, T)
    ts = np.linspace(0.0, 1.0, 2001)
    for i in range(3):
        pts = seg_world[i, 0, 0] + ts[:, None] * (seg_world[i, 0, 1] - seg_world[i, 0, 0]) - T[i, :3, 3]
        outside = np.clip(np.abs(pts) - 0.01, 0.0, None)
        expected = np.linalg.norm(outside, axis=1).min()
        assert res.distance[i, 0] == pytest.approx(expected, abs=2e-5)


def test_q_zero_has_no_self_penetration(hand: Hand) -> None:
    res = hand.coll.self_collision(hand.kin.link_poses(hand.q_zero())[0])
    assert len(res.pairs) > 0
    assert res.penetrating(tolerance=1e-3) == [], (
        "penetrating at q = 0 (add them to collision.exclude_pairs?)"
    )


def test_self_pairs_skip_adjacent_links(hand: Hand) -> None:
    model = hand.kin.mj_model
    for a, b in hand.coll.self_pairs:
        wa, wb = int(model.body_weldid[model.body(a).id]), int(model.body_weldid[model.body(b).id])
        assert wa != wb
        assert int(model.body_weldid[model.body_parentid[wa]]) != wb
        assert int(model.body_weldid[model.body_parentid[wb]]) != wa
    a, b = hand.coll.self_pairs[0]
    fewer = HandCollision(model, hand.coll.link_names, exclude_pairs=[(b, a)])
    assert (a, b) not in fewer.self_pairs and len(fewer.self_pairs) == len(hand.coll.self_pairs) - 1
    with pytest.raises(UnknownNameError, match="valid links"):
        HandCollision(model, hand.coll.link_names, exclude_pairs=[(a, "no_such_link")])


def test_finger_forced_into_another_is_detected(hand: Hand) -> None:
    """Seeded random configurations until two fingers interpenetrate; MuJoCo must agree."""
    kin, coll = hand.kin, hand.coll
    finger_pairs = [
        k
        for k, (a, b) in enumerate(coll.self_pairs)
        if kin.root_body not in (hand.finger_of(a), hand.finger_of(b))
        and hand.finger_of(a) != hand.finger_of(b)
    ]
    assert finger_pairs, "the hand has no pair of links on different fingers"
    rng = np.random.default_rng(11)
    found = None
    for _ in range(20):
        q = kin.sample_q(20, rng)
        res = coll.self_collision(kin.link_poses(q))
        depth = res.depth[:, finger_pairs]
        if depth.max() > 2e-3:
            i, k = np.unravel_index(np.argmax(depth), depth.shape)
            found = (q[i], finger_pairs[k], float(depth[i, k]))
            break
    assert found is not None, "no configuration pushed one finger into another"
    q, k, depth = found
    a, b = coll.self_pairs[k]
    model = kin.mj_model
    data = mujoco.MjData(model)
    kin.fill_mujoco_qpos(data.qpos, q, hand.identity)
    mujoco.mj_forward(model, data)

    def geoms(body: str) -> list[int]:
        bid = model.body(body).id
        return [
            g
            for g in range(
                int(model.body_geomadr[bid]), int(model.body_geomadr[bid] + model.body_geomnum[bid])
            )
            if model.geom_contype[g] or model.geom_conaffinity[g]
        ]

    ref = min(mujoco.mj_geomDistance(model, data, ga, gb, 1.0, None) for ga in geoms(a) for gb in geoms(b))
    assert ref == pytest.approx(-depth, abs=1e-6)
    # MuJoCo's own collision pass sees this pair in contact too
    pairs = {
        frozenset((model.body(model.geom_bodyid[c.geom1]).name, model.body(model.geom_bodyid[c.geom2]).name))
        for c in data.contact[: data.ncon]
    }
    assert frozenset((a, b)) in pairs
