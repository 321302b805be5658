"""The logging rule: array batches are counted and sampled (bounded), per-item batches logged whole."""

from __future__ import annotations

import json

import numpy as np
import pytest

from dexonomy_core.logging import RunInfo, make_stage_log, sample_rows
from dexonomy_core.records import AlignmentBatch, AlignmentCandidate
from dexonomy_core.stages import Drop, StageResult
from dexonomy_core.versions import versions as software_versions


def big_batch(n: int, seed: int = 0) -> AlignmentBatch:
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    # outcome mix like the paper's ablation: most samples fail the energy filter
    rejected = rng.choice([-1, 0, 1, 2, 3], size=n, p=[0.02, 0.08, 0.65, 0.15, 0.10]).astype(np.int16)
    return AlignmentBatch(
        batch_id="e0",
        hand="allegro",
        object_ids=("mug",),
        template_names=("fingertip_wide",),
        template_types=("fingertip",),
        filter_names=("pose", "energy", "penetration", "quality"),
        filter_reasons=(
            "object behind the palm",
            "a contact > 2 cm / 30° off",
            "skeleton in the object",
            "QP > 0.01",
        ),
        sample_id=np.arange(n),
        object_index=np.zeros(n),
        template_index=np.zeros(n),
        scale=np.full(n, 0.08),
        T_hand_obj=np.concatenate([rng.normal(size=(n, 3)) * 0.05, q], axis=1),
        energy=rng.random(n),
        rejected_by=rejected,
    )


def test_sample_rows_bounded_deterministic_stratified() -> None:
    rejected = np.array([-1] * 3 + [0] * 1000 + [1] * 10 + [2] * 0 + [3] * 50)
    rows = sample_rows(rejected, 4, 64)
    assert len(rows) == 64
    np.testing.assert_array_equal(rows, sample_rows(rejected, 4, 64))
    picked = rejected[rows]
    # every non-empty outcome appears; the rare ones are taken whole
    assert (picked == -1).sum() == 3 and (picked == 1).sum() == 10
    assert (picked == 3).sum() > 10 and (picked == 0).sum() > 10
    assert len(np.unique(rows)) == len(rows)
    # small batches are logged whole; size 0 logs nothing
    assert len(sample_rows(rejected[:20], 4, 64)) == 20
    assert len(sample_rows(rejected, 4, 0)) == 0


def test_array_batch_log_is_bounded_and_counts_everything() -> None:
    full = big_batch(100_000)
    result = StageResult.from_alignment("align", "warp", full, timings={"optimise": 1.2})
    log = make_stage_log(result, epoch=2, sample_size=256)
    assert log.sampled and log.sample_size == 256
    assert len(log.records) + len(log.drops) == 256
    assert log.n_in == 100_000 and log.n_out == int(full.kept_mask.sum())
    assert log.removed_by == full.filter_counts()
    assert sum(log.removed_by.values()) + log.n_out == 100_000
    # filter reports chain: each filter sees what the previous ones left
    assert log.filters[0].n_in == 100_000
    for a, b in zip(log.filters, log.filters[1:], strict=False):
        assert b.n_in == a.n_in - a.removed
    assert all(isinstance(r, AlignmentCandidate) for r in log.records)
    assert all(d.reason.startswith(d.filter + ": ") for d in log.drops)
    assert {d.filter for d in log.drops} == set(full.filter_names)
    text = json.dumps(log.to_dict())
    assert len(text) < 300_000  # 256 candidates, not 100k
    assert log.summary()["timings"] == {"optimise": 1.2} and log.epoch == 2


def test_per_item_log_keeps_every_record() -> None:
    full = big_batch(1000)
    cands = full.candidates()
    drops = [Drop(c.id, "index finger 3.1 mm from the object (limit 2 mm)", "contact") for c in cands[::2]]
    kept_c = cands[1::2]
    result = StageResult.from_items("refine", "mujoco", cands, kept_c, drops)
    log = make_stage_log(result, sample_size=4)
    assert not log.sampled and log.sample_size is None
    assert len(log.records) == len(kept_c) and len(log.drops) == len(drops)
    assert log.removed_by == {"contact": len(drops)}


def test_run_info_versions_and_config(tmp_path) -> None:
    run = RunInfo.create(tmp_path / "r", seed=5, config={"hand": "allegro", "scales": [0.05, 0.1]})
    assert run.run_dir.is_dir() and run.run_id
    versions = run.versions
    for key in ("python", "numpy", "mujoco", "warp-lang", "mcap", "dexonomy"):
        assert key in versions
    import numpy

    assert versions["numpy"] == numpy.__version__
    data = json.loads(json.dumps(run.to_dict()))
    assert data["seed"] == 5 and data["config"]["scales"] == [0.05, 0.1]
    assert software_versions() is software_versions()  # cached per process
    with pytest.raises(Exception, match="log_sample_size"):
        RunInfo("x", tmp_path, log_sample_size=-1)
