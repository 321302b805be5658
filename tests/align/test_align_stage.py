"""The Warp alignment stage end to end on primitives of known size (device "cpu")."""

from __future__ import annotations

import numpy as np
import pytest
from dexonomy_plugins.align_warp.arrays import AlignmentInputs, Candidates
from dexonomy_plugins.align_warp.stage import FILTERS, WarpAligner
from dexonomy_plugins.align_warp.synthetic import (
    CENTRE,
    box,
    box_template,
    cylinder,
    cylinder_template,
    sphere,
    sphere_template,
)

from dexonomy_core.errors import ConfigError, StageError

CASES = {
    "sphere": (sphere, sphere_template),
    "box": (box, box_template),
    "cylinder": (cylinder, cylinder_template),
}


def _run(shape: str, samples: int = 192, seed: int = 0, **config):
    make_obj, make_tpl = CASES[shape]
    obj, scale = make_obj()
    inputs = AlignmentInputs([make_tpl()], [obj], [scale], samples=samples, seed=seed)
    return WarpAligner(config).align_arrays(inputs), obj, scale


@pytest.mark.parametrize("shape", sorted(CASES))
def test_best_candidate_matches_the_fingertips(shape: str) -> None:
    result, _, scale = _run(shape)
    c = result.candidates
    assert result.kept >= 1
    best = int(np.argmin(c.energy))
    assert c.max_contact_dist[best] < 1e-3  # metres
    assert c.max_contact_angle_deg[best] < 5.0
    # the templates were built around an object centred at CENTRE: the best pose puts it there
    # along the directions the contacts determine (box: x only, the fingers may slide on the
    # faces; cylinder: off its axis, root y)
    fixed = {"sphere": [0, 1, 2], "box": [0], "cylinder": [0, 2]}[shape]
    assert np.linalg.norm((c.obj_pos[best] - CENTRE)[fixed]) < 1e-3
    assert c.scale[best] == pytest.approx(scale)
    # every kept candidate passed the contact filter in real units
    assert np.all(c.max_contact_dist <= 0.015) and np.all(c.max_contact_angle_deg <= 30.0)
    # counts add up: nothing is padded back in
    assert result.samples == 192
    assert list(result.removed_by) == list(FILTERS)
    assert result.samples - sum(result.removed_by.values()) == result.kept
    assert np.array_equal(np.flatnonzero(result.removed_at == -1), np.sort(c.sample_index))
    for k, name in enumerate(FILTERS):
        assert int((result.removed_at == k).sum()) == result.removed_by[name]
    rates = result.pass_rates(FILTERS, by="object")[shape]
    assert rates["kept"] == result.kept and 0 < rates["contact_match"] <= 1
    # the core's batched QP ran (μ = 0.2 / 0.001): these opposed fingertip grasps are force closure
    assert result.skipped_filters == []
    assert np.all(c.quality < 0.01)


def test_same_seed_same_result_and_other_seed_differs() -> None:
    a, _, _ = _run("box", samples=64, seed=7, steps=30)
    b, _, _ = _run("box", samples=64, seed=7, steps=30)
    c, _, _ = _run("box", samples=64, seed=8, steps=30)
    for key, value in a.candidates.__dict__.items():
        np.testing.assert_array_equal(value, getattr(b.candidates, key), err_msg=key)
    assert a.removed_by == b.removed_by
    assert not np.array_equal(a.candidates.obj_pos, c.candidates.obj_pos)


def test_quality_filter_is_pluggable_and_counts_what_it_removes() -> None:
    calls = []

    def quality(points, normals, n_contacts, mu, scale):
        # a stand-in metric: the net of the unit inward normals (0 for an opposed grasp)
        calls.append((points.shape, tuple(mu), scale))
        mask = np.arange(points.shape[1])[None, :] < n_contacts[:, None]
        net = np.linalg.norm((normals * mask[..., None]).sum(axis=1), axis=1)
        return np.where(np.arange(len(points)) % 2 == 0, net, 1e9)  # reject every other grasp

    obj, scale = box()
    inputs = AlignmentInputs([box_template()], [obj], [scale], samples=64, seed=1)
    cfg = {"steps": 40, "quality_threshold": 0.5, "dedup_max_per_group": None, "dedup_min_distance": 1e-9}
    res = WarpAligner(cfg, quality_fn=quality).align_arrays(inputs)
    assert calls and calls[0][1] == (0.2, 0.001) and calls[0][0][1:] == (4, 3)
    assert np.allclose(calls[0][2], scale)
    reached = (
        64 - res.removed_by["pose_sanity"] - res.removed_by["contact_match"] - res.removed_by["skeleton"]
    )
    assert res.removed_by["quality"] >= reached // 2
    assert res.skipped_filters == []
    assert np.all(res.candidates.quality < 0.5)
    # contact points are returned in the object frame, metres: on the box surface
    half = 0.5 * np.array([0.06, 0.04, 0.10])
    pts = res.candidates.contact_points_obj
    assert np.all(np.abs(pts) <= half + 1e-4)
    assert np.all(np.isclose(np.abs(pts), half, atol=1e-4).any(axis=2))


def test_quality_filter_rejects_contacts_that_all_push_one_way() -> None:
    """Four fingertips on one face of the box match it perfectly but cannot hold it."""
    from dexonomy_plugins.align_warp.arrays import TemplateArrays

    hx = 0.03
    pts = CENTRE + np.array([[hx, 0.01, 0.02], [hx, -0.01, 0.02], [hx, 0.01, -0.02], [hx, -0.01, -0.02]])
    one_sided = TemplateArrays("one_face", pts, np.tile([-1.0, 0.0, 0.0], (4, 1)))
    obj, scale = box()
    inputs = AlignmentInputs([one_sided, box_template()], [obj], [scale], samples=96, seed=2)
    res = WarpAligner({"steps": 60, "dedup_max_per_group": None, "dedup_min_distance": 1e-9}).align_arrays(
        inputs
    )
    assert res.removed_by["quality"] > 0
    assert res.kept > 0 and set(res.candidates.template_index) == {1}  # only the opposed grasp survives
    assert np.all(res.candidates.quality < 0.01)


def test_summary_and_files(tmp_path) -> None:
    res, _, _ = _run("box", samples=32, steps=10, quality=False)
    paths = res.save(tmp_path / "run")
    import json

    summary = json.loads(paths["summary"].read_text())
    for key in (
        "samples",
        "kept",
        "removed_by",
        "seconds_total",
        "samples_per_second",
        "device",
        "seed",
        "config",
    ):
        assert key in summary
    assert summary["device"] == "cpu" and summary["samples"] == 32
    assert list(summary["removed_by"]) == list(FILTERS)
    assert summary["skipped_filters"] == ["quality"] and summary["removed_by"]["quality"] == 0
    from dexonomy_plugins.align_warp.stage import filter_reports

    reports = filter_reports(res)
    assert [r.name for r in reports] == list(FILTERS) and reports[0].n_in == 32
    assert reports[-1].n_in - reports[-1].removed == res.kept
    assert "15 mm" in reports[1].reason and "40 mm" in reports[1].reason
    back = Candidates.load_npz(paths["candidates"])
    np.testing.assert_array_equal(back.obj_quat, res.candidates.obj_quat)


def test_bad_config_and_inputs_say_what_to_do() -> None:
    with pytest.raises(ConfigError, match="valid keys"):
        WarpAligner({"stepz": 3})
    with pytest.raises(ConfigError, match="dedup_group"):
        WarpAligner({"dedup_group": "planet"})
    with pytest.raises(ConfigError, match="max_contact_depth"):
        WarpAligner({"max_contact_depth": -0.001})
    obj, scale = box()
    with pytest.raises(StageError, match="scales"):
        AlignmentInputs([box_template()], [obj], [0.0], samples=4)
    with pytest.raises(StageError, match="not available"):
        WarpAligner(device="cuda:7").align_arrays(
            AlignmentInputs([box_template()], [obj], [scale], samples=4)
        )


def test_registered_as_align_stage() -> None:
    import dexonomy_plugins.align_warp as plugin

    from dexonomy_core.registries import StageRegistry

    reg = StageRegistry()
    plugin.dexonomy_register_stages(reg)
    stage = reg.get_stage("align", "warp")({"steps": 5, "device": "cpu"})
    assert isinstance(stage, WarpAligner) and stage.config.steps == 5


@pytest.mark.gpu
def test_cuda_runs_the_same_code() -> None:
    import warp as wp

    if wp.get_cuda_device_count() == 0:
        pytest.skip("no CUDA device")
    obj, scale = box()
    inputs = AlignmentInputs([box_template()], [obj], [scale], samples=192, seed=0)
    cpu = WarpAligner().align_arrays(inputs)
    gpu = WarpAligner(device="cuda").align_arrays(inputs)
    assert gpu.device.startswith("cuda")
    best = int(np.argmin(gpu.candidates.energy))
    assert gpu.candidates.max_contact_dist[best] < 1e-3 and gpu.candidates.max_contact_angle_deg[best] < 5.0
    assert abs(gpu.kept - cpu.kept) <= 1
    assert (
        abs(gpu.removed_by["contact_match"] - cpu.removed_by["contact_match"]) <= 0.02 * inputs.total_samples
    )


def test_optimisation_hands_on_each_samples_lowest_energy_iterate() -> None:
    """With ``keep_best`` the pose handed on is never worse than where a sample started nor
    than Adam's last iterate (whose steps can overshoot a thin object's narrow basin)."""
    from dexonomy_plugins.align_warp.config import AlignConfig
    from dexonomy_plugins.align_warp.sampling import sample_initial_poses
    from dexonomy_plugins.align_warp.stage import WarpScene, energy_and_gradient, optimise, pack_params

    obj, scale = cylinder()
    inputs = AlignmentInputs([cylinder_template()], [obj], [scale], samples=128, seed=3)
    samples = sample_initial_poses(inputs)
    scene = WarpScene(inputs, samples.template_index, samples.object_index, "cpu")
    start = pack_params(samples.obj_quat, samples.obj_pos, samples.scale)
    last = optimise(scene, start.copy(), AlignConfig(keep_best=False), (scale, scale))
    best = optimise(scene, start.copy(), AlignConfig(keep_best=True), (scale, scale))
    k_p, k_n = AlignConfig().k_p, AlignConfig().k_n
    e_start, e_last, e_best = (energy_and_gradient(scene, p, k_p, k_n)[0] for p in (start, last, best))
    assert np.all(e_best <= e_start + 1e-6) and np.all(e_best <= e_last + 1e-6)
    assert np.any(e_best < e_last - 1e-6)  # some samples ended above their best: the option matters
