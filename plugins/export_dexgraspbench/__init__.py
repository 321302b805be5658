"""Built-in exporter ``export_dexgraspbench``: a run's grasps as DexGraspBench files (docs/protocol.md).

A plain function, not a sink: an export reads a finished (or partly finished) run folder and
needs no hook. Use :func:`export_dexgraspbench` or ``dexonomy export dexgraspbench RUN_DIR --out DIR``.
"""

from dexonomy_plugins.export_dexgraspbench.exporter import (
    KEYS,
    ExportReport,
    config_dirname,
    export_dexgraspbench,
)

__all__ = ["KEYS", "ExportReport", "config_dirname", "export_dexgraspbench"]
