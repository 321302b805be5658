"""The ``refine:mujoco`` stage: conformance suite, records, drops, registration."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import pytest
from dexonomy_plugins.refine_mujoco.cases import Case, make_case
from dexonomy_plugins.refine_mujoco.stage import MujocoRefineStage

from dexonomy_core.conformance import StageConformance
from dexonomy_core.records.grasp import RefinedGrasp


def _cases() -> list[Case]:
    from dexonomy_core.hand import load_hand

    hand = load_hand("allegro")
    return [
        make_case("allegro_tripod_sphere", hand, gap_m=0.003),
        make_case("allegro_tripod_sphere", hand, gap_m=-0.03),
        make_case("allegro_pinch_box", hand, gap_m=0.003),
    ]


def _stage(config: Mapping[str, Any], cases: list[Case]) -> MujocoRefineStage:
    return MujocoRefineStage(
        config,
        templates=[c.template for c in cases],
        pieces={c.object_id: c.pieces_normalised for c in cases},
    )


class TestMujocoRefineConformance(StageConformance):
    config: Mapping[str, Any] = {}
    _made: list[Case] | None = None

    def _case_list(self) -> list[Case]:
        if TestMujocoRefineConformance._made is None:
            TestMujocoRefineConformance._made = _cases()
        return TestMujocoRefineConformance._made

    def make_stage(self, config: Mapping[str, Any]) -> MujocoRefineStage:
        return _stage(config, self._case_list())

    def make_input(self) -> list[Any]:
        return [c.candidate(i) for i, c in enumerate(self._case_list())]


def test_stage_outputs_and_drops() -> None:
    cases = _cases()
    stage = _stage({}, cases)
    batch = [c.candidate(i) for i, c in enumerate(cases)]
    result = stage.run(batch)
    assert result.kind == "refine" and result.name == "mujoco"
    assert [r.id for r in result.output] == [batch[0].id]
    kept = result.output[0]
    assert isinstance(kept, RefinedGrasp) and kept.passed
    assert kept.joint_names == tuple(stage._refiner("allegro").hand.joint_names)
    for pose in (kept.pregrasp, kept.grasp, kept.squeeze):
        assert pose is not None and pose.qpos.shape == (16,)
    assert kept.quality < 1e-3 and kept.contacts
    assert RefinedGrasp.from_dict(kept.to_dict()) == kept
    drops = {d.id: d for d in result.drops}
    assert drops[batch[1].id].filter == "penetration" and "inside the object" in drops[batch[1].id].reason
    assert drops[batch[2].id].filter == "quality"
    assert isinstance(drops[batch[2].id].record, RefinedGrasp)
    assert result.removed_by() == {"penetration": 1, "quality": 1}


def test_unknown_template_or_object_is_an_input_drop() -> None:
    cases = _cases()[:1]
    stage = MujocoRefineStage({}, templates=[c.template for c in cases])
    result = stage.run([cases[0].candidate(0)])
    assert not result.output
    (drop,) = result.drops
    assert drop.filter == "input" and "objects_dir" in drop.reason
    stage = MujocoRefineStage({}, pieces={cases[0].object_id: cases[0].pieces_normalised})
    (drop,) = stage.run([cases[0].candidate(0)]).drops
    assert drop.filter == "input" and "template" in drop.reason


def test_unknown_config_key_names_valid_keys() -> None:
    from dexonomy_core.errors import ConfigError

    with pytest.raises(ConfigError, match="pregrasp_margin_m"):
        MujocoRefineStage({"pregrasp_margn_m": 0.03})


def test_plugin_registers_refine_mujoco() -> None:
    from dexonomy_plugins import refine_mujoco

    from dexonomy_core.registries import StageRegistry

    registry = StageRegistry()
    refine_mujoco.dexonomy_register_stages(registry)
    stage = registry.get_stage("refine", "mujoco")({"pregrasp_margin_m": 0.03})
    assert isinstance(stage, MujocoRefineStage) and stage.config.pregrasp_margin_m == 0.03
