from __future__ import annotations

import numpy as np
import pytest

from dexonomy_core import metrics


def test_rates() -> None:
    assert metrics.grasp_success_rate(3, 4) == 0.75
    assert metrics.grasp_success_rate(0, 0) == 0.0
    assert metrics.grasp_success_rate_per_request(3, 2, 10) == 0.15
    pairs = [("a@0.05", False), ("a@0.05", True), ("b@0.05", False), ("a@0.08", False)]
    assert metrics.object_success_rate(pairs) == pytest.approx(1 / 3)


def test_contact_metrics_from_distances() -> None:
    d = np.array([0.0005, 0.0019, 0.0021, -0.0003, 0.05])
    assert metrics.contact_link_number(d) == 3
    assert metrics.penetration_depth_mm(d) == pytest.approx(0.3)
    assert metrics.penetration_depth_mm(np.array([0.001, 0.2])) == 0.0
    assert metrics.contact_distance_consistency_mm([0.001, -0.0002, 0.0004]) == pytest.approx(1.2)


def test_diversity_is_one_for_collinear_features_and_lower_for_spread() -> None:
    rng = np.random.default_rng(0)
    t = rng.normal(size=(200, 1))
    collinear = np.hstack([t, 2 * t, -t])
    assert metrics.diversity(collinear) == pytest.approx(1.0)
    iso = rng.normal(size=(2000, 3))
    assert metrics.diversity(iso) == pytest.approx(1 / 3, abs=0.05)
    assert np.isnan(metrics.diversity(iso[:1]))


def test_diversity_features_axis_angle() -> None:
    # 90 degrees about z
    q = np.array([[np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], [1, 0, 0, 0]])
    f = metrics.diversity_features(np.zeros((2, 3)), q, np.ones((2, 2)))
    np.testing.assert_allclose(f[0, 3:6], [0, 0, np.pi / 2], atol=1e-12)
    np.testing.assert_allclose(f[1, 3:6], 0, atol=1e-12)
    # q and -q are the same rotation
    f2 = metrics.diversity_features(np.zeros((1, 3)), -q[:1], np.ones((1, 2)))
    np.testing.assert_allclose(f2[0, 3:6], f[0, 3:6], atol=1e-12)


def test_summary_over_successes() -> None:
    s = metrics.summarise_contact_metrics([4, 6], [0.1, 0.3], [0.0, 0.2], [0.0, 0.0])
    assert s.cln_mean == 5 and s.cdc_median_mm == pytest.approx(0.2) and s.pd_max_mm == pytest.approx(0.2)
    empty = metrics.summarise_contact_metrics([], [], [], [])
    assert empty.count == 0 and np.isnan(empty.cln_mean)
