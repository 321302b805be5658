"""Every record round-trips through JSON, validates its arrays, and is immutable."""

from __future__ import annotations

import json

import numpy as np
import pytest

from dexonomy_core.records import (
    AlignmentBatch,
    AlignmentCandidate,
    AlignmentRequest,
    Contact,
    ContactGroup,
    Grasp,
    GraspTemplate,
    HandPose,
    MeasuredContact,
    PreparedObject,
    RecordError,
    RefinedGrasp,
    StageVerdict,
    ValidationResult,
    required_groups_from_contacts,
)

RNG = np.random.default_rng(0)


def _quat() -> np.ndarray:
    q = RNG.normal(size=4)
    return q / np.linalg.norm(q)


def _pose() -> np.ndarray:
    return np.concatenate([RNG.normal(size=3) * 0.1, _quat()])


def make_template() -> GraspTemplate:
    return GraspTemplate(
        hand="allegro",
        grasp_type="fingertip",
        name="fingertip_wide",
        joints={"ffj0": 0.1, "ffj1": 0.5, "thj0": 1.2},
        contacts=(
            Contact("ff_tip", [0.0, 0.0, 0.012], [0.0, 0.0, 1.0], keypoint="ff_pad"),
            Contact("th_tip", [0.0, 0.01, 0.0], [0.0, 1.0, 0.0]),
        ),
        required_groups=(ContactGroup("index", ("ff_tip", "ff_mid")), ContactGroup("thumb", ("th_tip",))),
        n_evo=1,
        parent="fingertip_wide0",
        source="taxonomy/templates/allegro/fingertip_wide.yaml",
    )


def make_object() -> PreparedObject:
    return PreparedObject(
        id="mug",
        folder="/data/objects/mug",
        normalised_mesh="mesh/normalised.obj",
        convex_pieces=("urdf/meshes/convex_piece_0.obj", "urdf/meshes/convex_piece_1.obj"),
        source="/raw/mug.obj",
        source_sha256="ab" * 32,
        source_offset=[0.1, 0.2, 0.3],
        source_scale=0.07,
        volume=1.3,
        mass=1.3,
        center_of_mass=[0.0, 0.01, -0.02],
        inertia=np.diag([0.2, 0.3, 0.25]),
        info={"obb": [1, 2, 3], "repairs": ["merged shells"]},
    )


def make_batch(n: int = 50) -> AlignmentBatch:
    return AlignmentBatch(
        batch_id="e1",
        hand="allegro",
        object_ids=("mug", "box"),
        template_names=("fingertip_wide", "fingertip_narrow"),
        template_types=("fingertip", "fingertip"),
        filter_names=("pose", "energy", "penetration"),
        filter_reasons=(
            "object behind the palm",
            "a contact farther than 2 cm or 30°",
            "skeleton inside the object",
        ),
        sample_id=np.arange(100, 100 + n),
        object_index=RNG.integers(0, 2, n),
        template_index=RNG.integers(0, 2, n),
        scale=RNG.choice([0.05, 0.1], n),
        T_hand_obj=np.stack([_pose() for _ in range(n)]),
        energy=np.where(RNG.random(n) < 0.1, np.nan, RNG.random(n)),
        rejected_by=RNG.integers(-1, 3, n),
        values={"max_contact_distance_m": RNG.random(n)},
    )


def make_refined() -> RefinedGrasp:
    joints = ("ffj0", "ffj1", "thj0")
    return RefinedGrasp(
        id="e1:7",
        hand="allegro",
        object_id="mug",
        object_scale=0.08,
        template="fingertip_wide",
        grasp_type="fingertip",
        T_world_obj=_pose(),
        joint_names=joints,
        pregrasp=HandPose(_pose(), [0.0, 0.1, 0.2]),
        grasp=HandPose(_pose(), [0.1, 0.2, 0.3]),
        squeeze=HandPose(_pose(), [0.15, 0.25, 0.35]),
        contacts=(MeasuredContact("ff_tip", [0, 0, 0.01], [0, 0, 1.0], [0.01, 0.02, 0.03], 0.0004, 0.3),),
        quality=2e-4,
        checks={"joint_limits": True, "penetration": True, "contact": True, "quality": True},
        steps=120,
    )


def make_validation(success: bool = False) -> ValidationResult:
    return ValidationResult(
        id="e1:7",
        success=success,
        displacement=[0.001, 0.07, np.nan, np.nan, np.nan, np.nan],
        rotation=[0.01, 0.3, np.nan, np.nan, np.nan, np.nan],
        reason="" if success else "moved 7.0 cm under -x (limit 5 cm)",
        friction="hard",
        penetration=0.0002,
        sim_steps=1000,
        seconds=0.4,
    )


def make_grasp() -> Grasp:
    refined = make_refined()
    cand = AlignmentCandidate("e1:7", "allegro", "mug", 0.08, "fingertip_wide", "fingertip", _pose(), 0.01)
    return Grasp.from_stages(
        cand,
        n_evo=1,
        refined=refined,
        validation=make_validation(),
        verdicts=(
            StageVerdict("align", "warp", True),
            StageVerdict("refine", "mujoco", True),
            StageVerdict("validate", "mujoco", False, "moved 7.0 cm under -x (limit 5 cm)", "displacement"),
        ),
        metrics={"cln": 4.0, "cdc_mm": 0.2, "pd_mm": 0.0},
    )


MAKERS = [
    make_template,
    make_object,
    make_batch,
    make_refined,
    make_validation,
    make_grasp,
    lambda: make_batch().candidate(3),
    lambda: AlignmentRequest("e0", "allegro", (make_template(),), (make_object(),), (0.05, 0.1), 64),
    lambda: HandPose.from_qpos(np.arange(10.0)),
]


@pytest.mark.parametrize("make", MAKERS)
def test_json_round_trip(make) -> None:
    rec = make()
    text = json.dumps(rec.to_dict())
    back = type(rec).from_dict(json.loads(text))
    assert back == rec
    assert json.dumps(back.to_dict()) == text


def test_equality_compares_values() -> None:
    g = make_grasp()
    assert g == make_grasp().replace(
        T_world_obj=g.T_world_obj, pregrasp=g.pregrasp, grasp=g.grasp, squeeze=g.squeeze
    )
    assert g != g.replace(metrics={"cln": 5.0})
    assert g.validation is not None
    assert g != g.replace(validation=g.validation.replace(displacement=np.zeros(6)))
    batch = make_batch()
    assert batch != batch.replace(T_hand_obj=batch.T_hand_obj + 1e-9)


@pytest.mark.parametrize("make", MAKERS)
def test_json_schema_describes_to_dict(make) -> None:
    jsonschema = pytest.importorskip("jsonschema")
    rec = make()
    schema = type(rec).json_schema()
    assert schema["title"] == f"dexonomy.{type(rec).__name__}"
    data = json.loads(json.dumps(rec.to_dict()).replace("NaN", "null"))
    jsonschema.validate(data, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**data, "not_a_field": 1}, schema)


def test_arrays_are_validated_and_read_only() -> None:
    with pytest.raises(RecordError, match=r"shape \(4,\), expected \(3,\)"):
        Contact("ff_tip", [0, 0, 0, 0], [0, 0, 1.0])
    with pytest.raises(RecordError, match="unit normal"):
        Contact("ff_tip", [0, 0, 0], [0, 0, 2.0])
    c = Contact("ff_tip", [0, 0, 0.01], [0, 0, 1.0])
    with pytest.raises(ValueError):
        c.point[0] = 1.0
    with pytest.raises(AttributeError):
        c.link = "other"  # type: ignore[misc]
    batch = make_batch()
    with pytest.raises(RecordError, match="N = 50"):
        batch.replace(energy=np.zeros(49))
    with pytest.raises(RecordError, match="duplicates"):
        batch.replace(sample_id=np.zeros(50))
    with pytest.raises(RecordError, match="indexes no filter"):
        batch.replace(rejected_by=np.full(50, 3))
    with pytest.raises(RecordError, match="no field"):
        Contact.from_dict({"link": "a", "point": [0, 0, 0], "normal": [0, 0, 1], "pointt": 1})


def test_batch_masks_counts_subsets_and_candidates() -> None:
    batch = make_batch(200)
    counts = batch.filter_counts()
    assert list(counts) == ["pose", "energy", "penetration"]
    assert sum(counts.values()) + int(batch.kept_mask.sum()) == 200
    assert counts["energy"] == int(batch.removed_mask("energy").sum())
    kept = batch.kept()
    assert len(kept) == int(batch.kept_mask.sum()) and (kept.rejected_by == -1).all()
    cands = batch.candidates()
    assert [c.id for c in cands] == [f"e1:{s}" for s in kept.sample_id]
    i = int(np.flatnonzero(batch.kept_mask)[0])
    c = batch.candidate(i)
    assert c.object_id == batch.object_ids[batch.object_index[i]]
    np.testing.assert_array_equal(c.T_hand_obj, batch.T_hand_obj[i])
    assert c.values["max_contact_distance_m"] == batch.values["max_contact_distance_m"][i]
    j = int(np.flatnonzero(batch.rejected_by == 1)[0])
    assert batch.reason_of(j).startswith("energy: ")
    empty = batch.subset(np.zeros(200, dtype=bool))
    assert len(AlignmentBatch.from_json(empty.to_json())) == 0


def test_template_qpos_and_required_groups() -> None:
    t = make_template()
    np.testing.assert_array_equal(t.qpos(["thj0", "ffj0"]), [1.2, 0.1])
    with pytest.raises(RecordError, match="no angle for joint"):
        t.qpos(["nope"])
    fingers = {"index": ["ff_tip", "ff_mid"], "middle": ["mf_tip"], "thumb": ["th_tip"]}
    groups = required_groups_from_contacts(t.contacts, fingers, ["palm"])
    assert [g.name for g in groups] == ["index", "thumb"]
    with_palm = (*t.contacts, Contact("palm", [0, 0, 0], [1.0, 0, 0]))
    assert [g.name for g in required_groups_from_contacts(with_palm, fingers, ["palm"])][-1] == "palm"
    with pytest.raises(RecordError, match="belong to no finger"):
        required_groups_from_contacts((Contact("wrist", [0, 0, 0], [1.0, 0, 0]),), fingers, ["palm"])
    with pytest.raises(RecordError, match="names no parent"):
        t.replace(parent=None)


def test_grasp_assembly_and_verdicts() -> None:
    g = make_grasp()
    assert not g.success and g.failed_stage is not None and g.failed_stage.stage == "validate"
    refined = make_refined()
    cand = AlignmentCandidate(refined.id, "allegro", "mug", 0.08, "fingertip_wide", "fingertip", _pose())
    assembled = Grasp.from_stages(cand, refined=refined)
    np.testing.assert_array_equal(assembled.T_world_obj, refined.T_world_obj)  # refined pose wins
    assert assembled.squeeze == refined.squeeze and assembled.joint_names == refined.joint_names
    assert g.grasp is not None and g.grasp.as_qpos().shape == (10,)
    ok = g.replace(validation=make_validation(True), verdicts=g.verdicts[:2])
    assert ok.success
    cand = AlignmentCandidate("e1:8", "allegro", "mug", 0.08, "t", "fingertip", _pose())
    with pytest.raises(RecordError, match="different attempts"):
        Grasp.from_stages(cand, refined=make_refined())
    bare = Grasp.from_stages(
        cand, verdicts=(StageVerdict("refine", "mujoco", False, "no contact", "contact"),)
    )
    np.testing.assert_allclose(bare.T_world_obj, cand.T_hand_obj)
    assert bare.grasp is None and not bare.success
    with pytest.raises(RecordError, match="without a reason"):
        ValidationResult("x", False)
    with pytest.raises(RecordError, match="joint_names has 3"):
        make_refined().replace(grasp=HandPose(_pose(), [0.0]))


def test_object_mass_properties_scale() -> None:
    obj = make_object()
    com, inertia = obj.mass_properties(scale=0.1, mass=0.1)
    np.testing.assert_allclose(com, obj.center_of_mass * 0.1)
    np.testing.assert_allclose(inertia, obj.inertia * (0.1 / 1.3) * 0.01)
    assert obj.path("mesh/simplified.obj").as_posix() == "/data/objects/mug/mesh/simplified.obj"
