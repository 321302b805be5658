"""Every built-in stage passes the conformance suite opened with a real run context, on inputs
the built-in stages upstream of it make (what `dexonomy stages check KIND:NAME` runs)."""

from __future__ import annotations

from pathlib import Path

import pytest

from dexonomy_core.conformance import run_checks, standard_input
from dexonomy_core.plugins import registries

BUILTIN = [e.name for e in registries().stages.entries() if e.source in {
    "align_warp", "refine_mujoco", "validate_mujoco", "validate_mjwarp", "evolve_contacts"}]  # fmt: skip
CONFIG = {"validate:mjwarp": {"device": "cpu"}}  # Warp's CPU device: CI has no GPU


def test_every_builtin_kind_is_covered() -> None:
    assert {n.split(":")[0] for n in BUILTIN} == {"align", "refine", "validate", "evolve"}
    assert "validate:mjwarp" in BUILTIN


@pytest.mark.parametrize("stage", BUILTIN)
def test_builtin_stage_conforms(stage: str, demo_objects: Path) -> None:
    from dexonomy_core.hand import load_hand
    from dexonomy_core.objects.folder import prepared_object_records
    from dexonomy_core.stages import RunContext
    from dexonomy_core.templates import TemplateLibrary

    hand = load_hand("allegro")
    regs = registries()
    context = RunContext(
        hand=hand,
        templates=TemplateLibrary(hand).of_types(["fingertip"]),
        objects=tuple(prepared_object_records(demo_objects, None)),
        objects_dir=demo_objects,
        registries=regs,
    )
    if stage == "validate:mjwarp":
        pytest.importorskip(
            "mujoco_warp", reason="validate:mjwarp needs mujoco-warp (pip install 'dexonomy[gpu]')"
        )
    kind, name = stage.split(":")
    outcome = run_checks(
        regs.stages.get_stage(kind, name), standard_input(kind, context), CONFIG.get(stage, {}), context
    )
    assert [(rule, problem) for rule, problem in outcome if problem] == []
    assert len(outcome) == (6 if kind == "align" else 7)
