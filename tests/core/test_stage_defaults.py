"""Which stage a run uses when it names none: the one registered as the default on its device."""

from __future__ import annotations

import pytest

from dexonomy_core.errors import PluginError
from dexonomy_core.plugins import registries
from dexonomy_core.registries import StageRegistry
from dexonomy_core.synth import SynthConfig


def _factory(config):  # never built here
    raise AssertionError


def test_the_device_family_picks_the_default_and_cuda_falls_back_to_cpu() -> None:
    reg = StageRegistry()
    reg.add("validate", "cpu_one", _factory, default_for=("cpu",))
    reg.add("validate", "other", _factory)
    assert reg.default_name("validate", "cpu") == "cpu_one"
    assert reg.default_name("validate", "cuda:1") == "cpu_one"  # no cuda default registered
    reg.add("validate", "gpu_one", _factory, default_for=("cuda",))
    assert reg.default_name("validate", "cuda:1") == "gpu_one"
    assert reg.default_name("validate", "cpu") == "cpu_one"


def test_two_defaults_or_none_is_one_clear_error() -> None:
    reg = StageRegistry()
    reg.add("align", "a", _factory, default_for=("cpu",))
    reg.add("align", "b", _factory, default_for=("cpu",))
    with pytest.raises(PluginError, match="align stages a, b are each registered as the default on cpu"):
        reg.default_name("align", "cpu")
    with pytest.raises(PluginError, match=r"no refine stage is registered as the default on cpu.*--refiner"):
        reg.default_name("refine", "cpu")
    with pytest.raises(PluginError, match="'tpu'"):
        reg.add("refine", "c", _factory, default_for=("tpu",))


def test_a_synth_config_names_every_stage_once_resolved() -> None:
    config = SynthConfig(hand="allegro", types="fingertip", objects_dir="o", out="r")
    assert config.validator is None
    named = config.with_stages(registries())
    assert (named.aligner, named.refiner, named.validator, named.evolver) == (
        "warp",
        "mujoco",
        "mujoco",
        "contacts",
    )
    given = SynthConfig(
        hand="allegro", types="fingertip", objects_dir="o", out="r", validator="gravity_first"
    )
    assert given.with_stages(registries()).validator == "gravity_first"
