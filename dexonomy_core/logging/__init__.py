"""Stage logging: run metadata, the sink contract, and the rule of what each sink receives.

Sinks are plugins (``dexonomy_register_sinks``; the MCAP sink is ``dexonomy_plugins.log_mcap``);
the pipeline sends each stage's :class:`StageLog` to every sink of the run.
"""

from dexonomy_core.logging.run import DEFAULT_SAMPLE_SIZE, RunInfo, new_run_id
from dexonomy_core.logging.sink import MemorySink, RunSinks, Sink, StageLog, make_stage_log, sample_rows

__all__ = [
    "DEFAULT_SAMPLE_SIZE",
    "MemorySink",
    "RunInfo",
    "RunSinks",
    "Sink",
    "StageLog",
    "make_stage_log",
    "new_run_id",
    "sample_rows",
]
