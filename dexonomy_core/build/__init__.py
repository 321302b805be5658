"""Dataset builds: a plan over hands x types x objects x scales x seeds, run unit by unit by an
executor (``local`` processes or ``ray``), resumable, summarised as one dataset."""

from dexonomy_core.build.dataset import (
    is_build,
    iter_grasps,
    run_folders,
    summarise_build,
    unit_runs,
    write_build_manifest,
)
from dexonomy_core.build.executor import Executor, ExecutorOptions, UnitOutcome
from dexonomy_core.build.plan import BuildPlan, BuildUnit, expand_units, load_plan, plan_from_dict
from dexonomy_core.build.run import BuildProgress, build, finished_units, run_unit

__all__ = [
    "BuildPlan",
    "BuildProgress",
    "BuildUnit",
    "Executor",
    "ExecutorOptions",
    "UnitOutcome",
    "build",
    "expand_units",
    "finished_units",
    "is_build",
    "iter_grasps",
    "load_plan",
    "plan_from_dict",
    "run_folders",
    "run_unit",
    "summarise_build",
    "unit_runs",
    "write_build_manifest",
]
