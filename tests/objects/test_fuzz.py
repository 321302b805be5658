"""Hypothesis-generated broken meshes (tools/faults/meshes.py) through the preparation of one
object: prepared, or refused with a reason — never an internal error (issue 25). The full
campaign, 1000 meshes through worker processes, is ``python tools/faults/fuzz.py``."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from objects_meshes import FAST

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "faults"))

from meshes import broken_meshes, write_case

from dexonomy_core.objects.batch import run_job


def _check(case, folder: Path) -> None:
    src = write_case(case, folder / "case")
    rec = run_job(str(src), str(folder / "objs"), "case", FAST.to_json(), "x")
    assert rec["status"] in ("ok", "failed"), rec
    if rec["status"] == "failed":
        reason = rec["reason"]
        assert "internal error" not in reason and "crashed" not in reason, (case.kinds, reason)
        assert " — " in reason, reason  # every refusal says what to do
    src.unlink()


@settings(max_examples=6, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))  # fmt: skip
@given(broken_meshes())
def test_broken_meshes_are_prepared_or_refused_with_a_reason(tmp_path_factory, case) -> None:
    _check(case, tmp_path_factory.mktemp("fuzz"))


@pytest.mark.slow
@settings(max_examples=150, deadline=None, database=None, suppress_health_check=list(HealthCheck))
@given(broken_meshes())
def test_many_broken_meshes(tmp_path_factory, case) -> None:
    _check(case, tmp_path_factory.mktemp("fuzz"))
