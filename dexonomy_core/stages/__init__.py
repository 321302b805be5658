"""Stage interfaces: the protocol of each stage kind, its records and the run context.

A stage is any object with ``kind``, ``name``, a validated ``config``, ``open(context)``,
``run(batch) -> StageResult`` and ``close()`` (:class:`Stage`; one protocol per kind:
:class:`Aligner`, :class:`Refiner`, :class:`Validator`, :class:`Evolver`); :class:`BaseStage`
is a convenient base. Plugins register stage factories with ``dexonomy_register_stages``;
:class:`dexonomy_core.pipeline.Pipeline` is the orchestrator: it opens the stages with the
run's :class:`RunContext`, chains them and sends every result to every sink.
:mod:`dexonomy_core.conformance` is the suite every implementation must pass
(``dexonomy stages check KIND:NAME``).
"""

from dexonomy_core.stages.base import (
    STAGE_PROTOCOLS,
    Aligner,
    BaseStage,
    Drop,
    Evolver,
    FilterReport,
    Refiner,
    Stage,
    StageConfig,
    StageResult,
    Validator,
    id_accounting_problems,
    item_id,
    validate_config,
)
from dexonomy_core.stages.context import RunContext

__all__ = [
    "STAGE_PROTOCOLS",
    "Aligner",
    "BaseStage",
    "Drop",
    "Evolver",
    "FilterReport",
    "Refiner",
    "RunContext",
    "Stage",
    "StageConfig",
    "StageResult",
    "Validator",
    "id_accounting_problems",
    "item_id",
    "validate_config",
]
