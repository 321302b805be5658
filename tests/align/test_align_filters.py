"""Contact match, skeleton-penetration filter (Warp ray + winding number), farthest-point de-duplication."""

from __future__ import annotations

import numpy as np
from dexonomy_plugins.align_warp.arrays import AlignmentInputs, TemplateArrays
from dexonomy_plugins.align_warp.config import AlignConfig
from dexonomy_plugins.align_warp.dedup import farthest_point_select
from dexonomy_plugins.align_warp.filters import contact_match, filter_reasons, skeleton_hits
from dexonomy_plugins.align_warp.stage import PoseEvaluation, WarpScene, pack_params
from dexonomy_plugins.align_warp.synthetic import CENTRE, box, box_template

from dexonomy_core.so3 import quat_from_axis_angle, quat_normalize

Z90 = quat_from_axis_angle(np.array([0.0, 0.0, 1.0]), np.pi / 2)
IDENT = np.array([1.0, 0.0, 0.0, 0.0])


def _hits(template: TemplateArrays, quats, positions, scales, inside_test: bool = True) -> np.ndarray:
    obj, _ = box()  # 6 x 4 x 10 cm at scale 1
    n = len(quats)
    inputs = AlignmentInputs([template], [obj], [1.0], samples=n)
    scene = WarpScene(inputs, np.zeros(n, dtype=int), np.zeros(n, dtype=int), "cpu")
    params = pack_params(np.array(quats), np.array(positions), np.array(scales))
    cfg = AlignConfig(skeleton_inside_test=inside_test)
    return skeleton_hits(scene, params, np.arange(n), cfg)


def _errors(dists_mm: list[float], m_pad: int = 15) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = len(dists_mm)
    dist = np.zeros((1, m_pad))
    dist[0, :m] = np.asarray(dists_mm) / 1000
    valid = np.zeros((1, m_pad), dtype=bool)
    valid[0, :m] = True
    return dist, np.ones((1, m_pad)), valid


def test_contact_match_needs_every_contact_of_a_small_template() -> None:
    cfg = AlignConfig(max_contact_dist=0.02)  # 2 cm tight, 4 cm loose (default), 80 % tight
    assert contact_match(*_errors([5, 5, 5, 19]), cfg)[0]
    # four contacts: ceil(0.8 * 4) = 4 must be tight, so one at 2.5 cm rejects the pose
    assert not contact_match(*_errors([5, 5, 5, 25]), cfg)[0]
    assert contact_match(
        *_errors([5, 5, 5, 25]), AlignConfig(max_contact_dist=0.02, contact_match_fraction=0.75)
    )[0]
    # the default tight bound is 1.5 cm
    assert not contact_match(*_errors([5, 5, 5, 19]), AlignConfig())[0]


def test_contact_match_lets_a_many_contact_wrap_leave_a_few_loose() -> None:
    cfg = AlignConfig(max_contact_dist=0.02)
    wrap = [5.0] * 12 + [25.0, 30.0, 35.0]  # 15 contacts: 12 tight, thumb and palm 2.5-3.5 cm off
    assert contact_match(*_errors(wrap), cfg)[0]
    assert not contact_match(*_errors(wrap), AlignConfig(max_contact_dist=0.02, contact_match_fraction=1.0))[
        0
    ]
    # one contact beyond the loose bound rejects the pose whatever the others do
    assert not contact_match(*_errors([5.0] * 14 + [45.0]), cfg)[0]
    # a wrong normal counts like a far contact
    dist, cos, valid = _errors([5.0] * 15)
    cos[0, :4] = np.cos(np.radians(40))  # 4 of 15 beyond 30°: only 11 tight < ceil(12)
    assert not contact_match(dist, cos, valid, cfg)[0]
    cos[0, :4] = np.cos(np.radians(70))  # and beyond the loose 60° too
    assert not contact_match(
        dist, cos, valid, AlignConfig(max_contact_dist=0.02, contact_match_fraction=0.5)
    )[0]


def test_skeleton_rejects_a_hand_pushed_through_and_keeps_one_beside() -> None:
    tpl = box_template()  # finger segments behind each contact + a palm segment x ∈ ±4 cm at z = 0
    _, s = box()
    beside = CENTRE  # the exact fit: the box touches the fingertips, the palm is 3 cm below it
    pushed = CENTRE - np.array([0.0, 0.0, 0.045])  # box pushed 4.5 cm into the palm: the palm crosses it
    hits = _hits(
        tpl, [IDENT, Z90, IDENT, Z90], [beside, beside + np.array([0.0, 0.0, 0.02]), pushed, pushed], [s] * 4
    )
    assert hits[0] == 0 and hits[1] == 0
    assert hits[2] >= 1 and hits[3] >= 1


def test_segment_fully_inside_needs_the_winding_test() -> None:
    palm_only = TemplateArrays(
        "palm_only",
        points=[[0.0, 0.0, 0.05]],
        normals=[[0.0, 0.0, 1.0]],
        segments=[[[-0.01, 0.0, 0.0], [0.01, 0.0, 0.0]]],  # 2 cm, well inside a 6 x 4 x 10 cm box
    )
    _, s = box()
    poses = ([IDENT, IDENT], [np.zeros(3), [0.0, 0.0, 0.06]], [s, s])  # inside / 1 cm above the box
    assert list(_hits(palm_only, *poses, inside_test=True)) == [1, 0]
    assert list(_hits(palm_only, *poses, inside_test=False)) == [0, 0]  # a ray alone misses it


def _cluster(rng: np.random.Generator, quat: np.ndarray, pos: np.ndarray, n: int):
    """n near-duplicates of one pose: ≈0.5° rotation and ≤0.5 mm translation jitter."""
    q = quat_normalize(np.array([quat]) + 0.004 * rng.normal(size=(n, 4)))
    return q, pos + rng.uniform(-5e-4, 5e-4, (n, 3))


def test_dedup_keeps_far_apart_poses_and_drops_near_duplicates() -> None:
    rng = np.random.default_rng(0)
    centres = [
        (IDENT, np.array([0.0, 0.0, 0.08])),
        (IDENT, np.array([0.05, 0.0, 0.08])),  # 5 cm away
        (quat_normalize(Z90), np.array([0.0, 0.0, 0.08])),  # turned 90°
    ]
    qs, ps, label = [], [], []
    for k, (q, p) in enumerate(centres):
        cq, cp = _cluster(rng, q, p, 6)
        qs.append(cq)
        ps.append(cp)
        label += [k] * 6
    quat, pos, lab = np.concatenate(qs), np.concatenate(ps), np.array(label)
    scale = np.full(len(quat), 0.06)
    order = rng.permutation(len(quat))
    kw = {"w_rot": 1.0, "w_trans": 10.0, "w_scale": 10.0}

    picked = farthest_point_select(quat, pos, scale, order, max_count=None, min_distance=0.1, **kw)
    assert picked[0] == order[0]
    assert sorted(lab[picked]) == [0, 1, 2]  # one per cluster, duplicates dropped
    assert len(farthest_point_select(quat, pos, scale, order, max_count=2, min_distance=0.1, **kw)) == 2
    # with a threshold below the jitter, nothing is a duplicate any more
    assert len(farthest_point_select(quat, pos, scale, order, max_count=None, min_distance=1e-6, **kw)) == 18


def test_dedup_scale_term() -> None:
    quat = np.array([IDENT, IDENT])
    pos = np.zeros((2, 3))
    scale = np.array([0.05, 0.10])
    order = np.arange(2)
    both = farthest_point_select(
        quat, pos, scale, order, max_count=None, min_distance=0.1, w_rot=1, w_trans=10, w_scale=10
    )
    one = farthest_point_select(
        quat, pos, scale, order, max_count=None, min_distance=0.1, w_rot=1, w_trans=10, w_scale=0
    )
    assert list(both) == [0, 1] and list(one) == [0]


def test_contact_depth_tells_inside_from_in_front() -> None:
    """The contact distances are unsigned; ``PoseEvaluation.depth`` says how far a contact is
    *inside*: shifting the box 6 mm along x puts one side's contacts 6 mm inside it and the other
    side's 6 mm in front of it, the same distance."""
    obj, s = box()
    inputs = AlignmentInputs([box_template()], [obj], [1.0], samples=3)
    scene = WarpScene(inputs, np.zeros(3, dtype=int), np.zeros(3, dtype=int), "cpu")
    shifts = np.array([[0.0, 0.0, 0.0], [0.006, 0.0, 0.0], [-0.006, 0.0, 0.0]])
    params = pack_params(np.array([IDENT] * 3), CENTRE + shifts, np.full(3, s))
    scene.closest(scene.params_array(params))
    ev = PoseEvaluation(scene, params, AlignConfig())
    valid = ev.valid[0]
    assert np.allclose(ev.depth[0, valid], 0.0, atol=1e-6) and np.allclose(ev.dist[0, valid], 0.0, atol=1e-6)
    for k in (1, 2):
        d, depth = ev.dist[k, valid], ev.depth[k, valid]
        moved = d > 1e-3  # the contacts on the two faces the shift moved
        assert moved.sum() >= 2 and np.allclose(d[moved], 0.006, atol=2e-4)
        assert np.isclose(depth.max(), 0.006, atol=2e-4)  # one face's contacts are inside ...
        assert (depth[moved] < 1e-6).any()  # ... the other face's in front


def test_a_deep_contact_is_not_tight() -> None:
    """``max_contact_depth``: a contact deeper than it counts as not tight, so a four-contact
    template loses the pose while a 15-contact wrap may keep a few deep contacts."""
    cfg = AlignConfig(max_contact_depth=0.005)
    dist, cos, valid = _errors([2, 2, 2, 8])
    depth = np.zeros_like(dist)
    assert contact_match(dist, cos, valid, cfg, depth)[0]
    depth[0, 3] = 0.008  # the 8 mm contact lies inside the object, not in front of it
    assert not contact_match(dist, cos, valid, cfg, depth)[0]
    assert contact_match(dist, cos, valid, AlignConfig(max_contact_depth=None), depth)[0]
    dist, cos, valid = _errors([8.0] * 15)
    depth = np.zeros_like(dist)
    depth[0, :3] = 0.008  # 12 of 15 tight >= ceil(0.8 * 15)
    assert contact_match(dist, cos, valid, cfg, depth)[0]
    depth[0, :4] = 0.008
    assert not contact_match(dist, cos, valid, cfg, depth)[0]
    assert "at most 5 mm inside the object" in filter_reasons(cfg)["contact_match"]
    assert "inside" not in filter_reasons(AlignConfig())["contact_match"]
