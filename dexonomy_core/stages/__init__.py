"""Stage interfaces and the pipeline that runs them.

A stage is any object with ``kind``, ``name``, a validated ``config`` and ``run(batch) ->
StageResult`` (:class:`Stage`); :class:`BaseStage` is a convenient base. Plugins register stage
factories with ``dexonomy_register_stages``; :class:`Pipeline` chains them by kind and name and
sends every stage's output to every sink. :mod:`dexonomy_core.stages.conformance` is the test
suite every implementation must pass.
"""

from dexonomy_core.stages.base import (
    BaseStage,
    Drop,
    FilterReport,
    Stage,
    StageConfig,
    StageResult,
    id_accounting_problems,
    item_id,
    validate_config,
)
from dexonomy_core.stages.pipeline import Pipeline, PipelineResult, StageSpec, adapt, build_stage

__all__ = [
    "BaseStage",
    "Drop",
    "FilterReport",
    "Pipeline",
    "PipelineResult",
    "Stage",
    "StageConfig",
    "StageResult",
    "StageSpec",
    "adapt",
    "build_stage",
    "id_accounting_problems",
    "item_id",
    "validate_config",
]
