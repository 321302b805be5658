"""The run dataset: append-only npz shards + a JSON manifest, a columnar reader, the run summary.

Layout of ``RUN_DIR/dataset/`` (schema version :data:`SCHEMA_VERSION`, ``docs/dataset.md``)::

    manifest.json         format, schema_version, hand, joint_names, meta, shards[] (file,
                          records, successes, units, bytes, sha256): the committed shards
    shard-00000000.npz    columns of every attempt of some units (no pickles)
    .lock                 flock held by the one writer

Write with :class:`DatasetWriter` (crash-safe, resumable: ``done_keys``), read with
:func:`load_run` (``.columns`` for numpy scans, ``.grasps()`` for records), summarise with
:func:`summarise_run` (the keys of ``RUN_DIR/summary.json``).

Example::

    from dexonomy_core.dataset import load_run, summarise_run

    ds = load_run("runs/allegro_fingertip")
    ok = ds.columns["success"]                       # (N,) bool
    grasp_qpos = ds.columns["grasp.qpos"][ok]        # (S, n) rad, ds.joint_names order
    summary = summarise_run(ds)                      # summary["gsr"], summary["per_type"]...
"""

from dexonomy_core.dataset.reader import RunDataset, UnitInfo, load_run
from dexonomy_core.dataset.schema import (
    COLUMNS,
    FORMAT_NAME,
    POSE_LABELS,
    SCHEMA_VERSION,
    DatasetError,
    UnitKey,
    decode_grasps,
    encode_units,
)
from dexonomy_core.dataset.summary import SUMMARY_KEYS, peak_rss_mb, summarise_run, write_summary
from dexonomy_core.dataset.writer import DatasetWriter, dataset_dir

__all__ = [
    "COLUMNS",
    "FORMAT_NAME",
    "POSE_LABELS",
    "SCHEMA_VERSION",
    "SUMMARY_KEYS",
    "DatasetError",
    "DatasetWriter",
    "RunDataset",
    "UnitInfo",
    "UnitKey",
    "dataset_dir",
    "decode_grasps",
    "encode_units",
    "load_run",
    "peak_rss_mb",
    "summarise_run",
    "write_summary",
]
