"""The MCAP sink writes records made here; the mcap reader gets back schemas, channels, counts, metadata."""

from __future__ import annotations

import json

import numpy as np
import pytest

from dexonomy_core.logging import RunInfo, make_stage_log
from dexonomy_core.plugins import registries
from dexonomy_core.records import (
    AlignmentBatch,
    Grasp,
    HandPose,
    MeasuredContact,
    RefinedGrasp,
    StageVerdict,
    ValidationResult,
)
from dexonomy_core.stages import Drop, StageResult


def alignment_batch(n: int, seed: int = 0) -> AlignmentBatch:
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return AlignmentBatch(
        batch_id="e0",
        hand="allegro",
        object_ids=("mug", "box"),
        template_names=("fingertip_wide",),
        template_types=("fingertip",),
        filter_names=("pose", "energy", "quality"),
        filter_reasons=("object behind the palm", "a contact > 2 cm / 30° off", "QP residual > 0.01"),
        sample_id=np.arange(n),
        object_index=rng.integers(0, 2, n),
        template_index=np.zeros(n),
        scale=rng.choice([0.05, 0.08], n),
        T_hand_obj=np.concatenate([rng.normal(size=(n, 3)) * 0.05, q], axis=1),
        energy=np.where(rng.random(n) < 0.01, np.nan, rng.random(n)),
        rejected_by=rng.choice([-1, 0, 1, 2], size=n, p=[0.05, 0.1, 0.7, 0.15]).astype(np.int16),
    )


def refined(i: int) -> RefinedGrasp:
    root = np.array([0.0, -0.1, 0.02 * i, 1.0, 0.0, 0.0, 0.0])
    return RefinedGrasp(
        id=f"e0:{i}",
        hand="allegro",
        object_id="mug",
        object_scale=0.08,
        template="fingertip_wide",
        grasp_type="fingertip",
        T_world_obj=np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]),
        joint_names=("a", "b"),
        pregrasp=HandPose(root + np.array([0, -0.02, 0, 0, 0, 0, 0]), [0.0, 0.0]),
        grasp=HandPose(root, [0.3, 0.4]),
        squeeze=HandPose(root, [0.35, 0.45]),
        contacts=(MeasuredContact("ff_tip", [0, 0, 0.01], [0, 0, 1.0], [0.0, -0.04, 0.0], 0.001, 0.5),),
        quality=1e-4 * i,
        checks={"contact": True, "quality": True},
        steps=100 + i,
    )


def write_run(tmp_path, n_align: int = 100_000, sample_size: int = 256):
    config = {"hand": "allegro", "type": "fingertip", "scales": [0.05, 0.08], "stages": [{"kind": "align"}]}
    run = RunInfo.create(tmp_path / "run", seed=42, config=config, log_sample_size=sample_size)
    sink = registries().sinks.get("mcap")(run)
    sink.open(run)
    full = alignment_batch(n_align)
    align = StageResult.from_alignment("align", "warp", full)
    align.seconds = 1.5
    sink.write_stage(make_stage_log(align, sample_size=run.log_sample_size))
    kept = [refined(i) for i in range(12)]
    drops = [
        Drop(f"e0:{100 + i}", f"thumb {2 + i} mm from the object (limit 2 mm)", "contact") for i in range(5)
    ]
    ref = StageResult("refine", "mujoco", kept, n_in=17, drops=drops, seconds=0.7)
    sink.write_stage(make_stage_log(ref))
    grasps = []
    for i, r in enumerate(kept[:4]):
        ok = i % 2 == 0
        val = ValidationResult(
            r.id, ok, np.full(6, 0.01 if ok else 0.09), np.zeros(6), "" if ok else "moved 9 cm under +x"
        )
        cand = full.candidate(0).replace(id=r.id)
        verdicts = (StageVerdict("validate", "mujoco", ok, val.reason),)
        grasps.append(Grasp.from_stages(cand, refined=r, validation=val, verdicts=verdicts))
    val_res = StageResult(
        "validate",
        "mujoco",
        [g for g in grasps if g.success],
        n_in=4,
        drops=[Drop(g.id, g.validation.reason, "displacement", g) for g in grasps if not g.success],
    )
    sink.write_stage(make_stage_log(val_res))
    sink.close()
    sink.close()  # closing twice is harmless
    return run, sink, full, kept


def test_mcap_file_reads_back(tmp_path) -> None:
    from dexonomy_plugins.log_mcap.reader import read_mcap

    run, sink, full, kept = write_run(tmp_path)
    files = list(run.run_dir.glob("*.mcap"))
    assert files == [sink.path] and sink.path.name == f"{run.run_id}.mcap"
    data = read_mcap(sink.path)
    assert data.profile == "dexonomy"
    # one channel per stage (+ its summary), Foxglove tf and scene
    assert set(data.channels) == {
        "/stages/align/warp",
        "/stages/align/warp/summary",
        "/stages/refine/mujoco",
        "/stages/refine/mujoco/summary",
        "/stages/validate/mujoco",
        "/stages/validate/mujoco/summary",
        "/tf",
        "/scene",
    }
    assert all(enc == "json" for enc, _ in data.channels.values())
    assert data.channels["/tf"][1] == "foxglove.FrameTransform"
    assert data.channels["/scene"][1] == "foxglove.SceneUpdate"
    assert data.channels["/stages/align/warp"][1] == "dexonomy.StageRecord.align"
    assert all(enc == "jsonschema" for enc, _ in data.schemas.values())
    # counts: the 100k batch is summarised + sampled, per-item stages are logged whole
    assert len(data.messages["/stages/align/warp"]) == 256
    summary = data.messages["/stages/align/warp/summary"][0]
    assert summary["n_in"] == 100_000 and summary["removed_by"] == full.filter_counts()
    assert summary["n_out"] == int(full.kept_mask.sum()) and summary["seconds"] == 1.5
    assert [f["name"] for f in summary["filters"]] == ["pose", "energy", "quality"]
    refine_msgs = data.messages["/stages/refine/mujoco"]
    assert len(refine_msgs) == 17 and sum(m["kept"] for m in refine_msgs) == 12
    assert all(m["reason"] for m in refine_msgs if not m["kept"])
    assert data.message_count == sum(len(v) for v in data.messages.values())
    # records come back equal to the ones written
    back = [RefinedGrasp.from_dict(m["record"]) for m in refine_msgs if m["kept"]]
    assert back == kept
    failed = [m for m in data.messages["/stages/validate/mujoco"] if not m["kept"]]
    assert len(failed) == 2 and failed[0]["record_type"] == "Grasp"
    assert Grasp.from_dict(failed[0]["record"]).validation.reason == "moved 9 cm under +x"
    # metadata: seed, the whole config, versions
    meta = data.metadata["dexonomy.run"]
    assert meta["run_id"] == run.run_id and meta["seed"] == "42"
    assert json.loads(meta["config"]) == dict(run.config)
    assert json.loads(meta["versions"])["numpy"] == np.__version__
    assert data.metadata["dexonomy.versions"]["mcap"] == run.versions["mcap"]


def test_a_log_cut_short_by_a_kill_is_still_readable(tmp_path) -> None:
    """A killed run's MCAP file has no summary and ends mid-record: it reads up to the damage."""
    from dexonomy_plugins.log_mcap.reader import read_mcap

    _, sink, _, _ = write_run(tmp_path)
    whole = read_mcap(sink.path)
    assert not whole.truncated
    data = sink.path.read_bytes()
    cut = tmp_path / "cut.mcap"
    for keep in (len(data) - 200, len(data) // 2, 100):
        cut.write_bytes(data[:keep])
        part = read_mcap(cut)
        assert part.truncated and part.profile == "dexonomy"
        for topic, msgs in part.messages.items():
            assert msgs == whole.messages[topic][: len(msgs)]  # a prefix, in order


def test_every_message_matches_its_schema(tmp_path) -> None:
    from dexonomy_plugins.log_mcap.reader import read_mcap

    jsonschema = pytest.importorskip("jsonschema")
    _, sink, _, _ = write_run(tmp_path, n_align=5000, sample_size=64)
    data = read_mcap(sink.path)
    for topic, msgs in data.messages.items():
        schema = data.schemas[data.channels[topic][1]][1]
        validator = jsonschema.Draft202012Validator(schema)
        for m in msgs:
            validator.validate(m)
    assert len(data.messages["/stages/align/warp"]) == 64


def test_foxglove_transforms_and_entities(tmp_path) -> None:
    from dexonomy_plugins.log_mcap.reader import read_mcap

    _, sink, _, _ = write_run(tmp_path, n_align=2000, sample_size=32)
    data = read_mcap(sink.path)
    tfs = {(m["parent_frame_id"], m["child_frame_id"]): m for m in data.messages["/tf"]}
    # refined grasp 3: hand root at its grasp pose, object at T_world_obj, quaternion w last
    hand = tfs[("world", "hand/refine:mujoco/e0:3")]
    assert hand["translation"] == {"x": 0.0, "y": -0.1, "z": pytest.approx(0.06)}
    assert hand["rotation"] == {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
    # an alignment candidate: hand at the origin, object at T_hand_obj
    first = data.messages["/stages/align/warp"][0]
    obj = tfs[("world", f"object/align:warp/{first['id']}")]
    T = np.array(first["record"]["T_hand_obj"])
    assert [obj["translation"][k] for k in "xyz"] == pytest.approx(T[:3])
    assert [obj["rotation"][k] for k in "wxyz"] == pytest.approx(T[3:])
    scenes = data.messages["/scene"]
    assert len(scenes) == 3
    entities = [e for s in scenes for e in s["entities"]]
    assert len(entities) == len(tfs)  # one hand and one object entity (and frame) per posed record
    ids = {e["id"] for e in entities}
    assert "refine:mujoco/e0:3/hand" in ids and "refine:mujoco/e0:3/object" in ids
    obj_entity = next(e for e in entities if e["id"] == "refine:mujoco/e0:3/object")
    assert obj_entity["frame_id"] == "object/refine:mujoco/e0:3" and obj_entity["frame_locked"]
    assert len(obj_entity["spheres"]) == 2  # the object and one contact


def test_mcap_options_are_validated_and_files_never_overwritten(tmp_path) -> None:
    from dexonomy_plugins.log_mcap.sink import McapSink

    from dexonomy_core.errors import ConfigError

    with pytest.raises(ConfigError, match="compresion"):
        McapSink({"compresion": "zstd"})
    with pytest.raises(ConfigError, match="zstd, lz4 or none"):
        McapSink({"compression": "gzip"})
    run = RunInfo.create(tmp_path, run_id="same", config={"mcap": {"compression": "lz4", "scene": False}})
    paths = []
    for _ in range(2):
        sink = McapSink.from_run(run)
        sink.open(run)
        sink.close()
        paths.append(sink.path.name)
    assert paths == ["same.mcap", "same-1.mcap"]
