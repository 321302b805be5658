"""Append-only, crash-safe writer of a run's dataset (``RUN_DIR/dataset/``).

Guarantees (tested by killing a writer with SIGKILL at random moments):

* **nothing committed is lost**: a unit is committed when the shard holding it has been
  renamed into place; a shard is written to a temporary file, flushed and fsync'ed, then
  ``os.replace``-d to ``shard-<seq>.npz`` (atomic on POSIX), then the manifest is rewritten the
  same way;
* **no half-written shard is ever visible**: readers only look at ``shard-*.npz``; temporary
  files (``.tmp-*``) are ignored and removed by the next writer;
* **no duplicates on resume**: a shard renamed into place but not yet listed in the manifest
  (killed between the two renames) is adopted on the next open; :attr:`DatasetWriter.done_keys`
  lists every committed unit and :meth:`DatasetWriter.add_unit` refuses a unit already written;
* **one writer at a time**: an exclusive ``flock`` on ``dataset/.lock`` (released by the kernel
  when the process dies, so a killed run never blocks its resume).

Units are buffered and committed together (``flush_units`` / ``flush_seconds``): what a kill
loses is only the buffered, uncommitted units, which are not in ``done_keys`` and so are run
again on resume. Committed units are always a prefix of the units added, in order.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import errno
import hashlib
import io
import json
import os
import re
import shutil
import time
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from dexonomy_core.dataset.schema import (
    FORMAT_NAME,
    SCHEMA_VERSION,
    TIMING_STATS,
    DatasetError,
    UnitKey,
    UnitPayload,
    check_columns,
    encode_units,
)

DATASET_DIRNAME = "dataset"
MANIFEST_NAME = "manifest.json"
LOCK_NAME = ".lock"
TMP_PREFIX = ".tmp-"
SHARD_RE = re.compile(r"^shard-(\d{8})\.npz$")


def dataset_dir(run_dir: str | os.PathLike[str]) -> Path:
    """The dataset folder of a run folder (``RUN_DIR/dataset``); a dataset folder is returned as is."""
    p = Path(run_dir)
    if (p / MANIFEST_NAME).is_file() and not (p / DATASET_DIRNAME).is_dir():
        return p
    return p / DATASET_DIRNAME


def shard_name(seq: int) -> str:
    return f"shard-{seq:08d}.npz"


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def is_disk_full(exc: BaseException) -> bool:
    """Whether an error is "no space left" (or a full quota)."""
    return isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT)


def atomic_write_bytes(path: Path, data: bytes, more: str = "") -> None:
    """Write ``data`` to ``path`` atomically: temp file in the same folder, fsync, rename, fsync dir.

    Raises:
        DatasetError: the disk is full (nothing was replaced; the temporary file is removed);
            ``more`` is appended to the space needed (e.g. the estimate for the rest of a run).
    """
    tmp = path.parent / f"{TMP_PREFIX}{path.name}-{os.getpid()}"
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        with contextlib.suppress(OSError):
            tmp.unlink()
        if is_disk_full(exc):
            free = shutil.disk_usage(path.parent).free
            raise DatasetError(
                f"{path.parent}: no space left on the device to write {path.name} "
                f"({len(data) / 1e6:.3g} MB needed, {free / 1e6:.3g} MB free{more})",
                "free some space there (or move the run folder), then run the same command again: "
                "it resumes after the last unit written",
            ) from None
        raise
    _fsync_dir(path.parent)


def shard_bytes(cols: Mapping[str, np.ndarray]) -> bytes:
    """The ``.npz`` bytes of a shard (uncompressed: scanning is I/O-bound, floats barely compress),
    the same bytes for the same columns: every member is dated 1980-01-01 (``np.savez`` dates
    them now)."""
    import zipfile

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
        for name, value in cols.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            with zf.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asanyarray(value), allow_pickle=False)
    return buf.getvalue()


def read_shard(path: Path, entry: Mapping[str, Any] | None = None) -> dict[str, np.ndarray]:
    """Every column of one shard (no pickles: ``allow_pickle=False``); checked against the schema.

    Args:
        path: the shard file.
        entry: its manifest entry; when it has ``sha256``/``bytes`` the file must match them.

    Raises:
        DatasetError: the file is missing, damaged (checksum, zip or schema), naming it.
    """
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise DatasetError(
            f"{path}: shard listed in the manifest cannot be read ({exc.strerror})",
            "restore it from a copy, or delete it and its manifest entry and resume the run",
        ) from None
    damaged = (
        entry is not None
        and "sha256" in entry
        and (
            len(data) != entry.get("bytes", len(data)) or hashlib.sha256(data).hexdigest() != entry["sha256"]
        )
    )
    if damaged:
        raise DatasetError(
            f"{path}: the shard is damaged (its SHA-256 differs from the manifest's)",
            "restore it from a copy, or delete it and resume the run to redo its units",
        )
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as z:
            cols = {k: z[k] for k in z.files}
    except Exception as exc:  # a damaged file must say which file it is
        raise DatasetError(
            f"{path}: cannot be read as a dataset shard ({exc})", "delete it and resume the run"
        ) from None
    check_columns(cols, str(path))
    return cols


def shard_units(cols: Mapping[str, np.ndarray]) -> list[UnitKey]:
    """The unit keys of a shard, in its unit-table order."""
    return [
        UnitKey(str(o), float(s), int(e), int(a))
        for o, s, e, a in zip(
            cols["unit.object_id"], cols["unit.scale"], cols["unit.epoch"], cols["unit.attempt"], strict=True
        )
    ]


def empty_manifest(meta: Mapping[str, Any] | None) -> dict[str, Any]:
    return {
        "format": FORMAT_NAME,
        "schema_version": SCHEMA_VERSION,
        "created": _now(),
        "updated": _now(),
        "hand": None,
        "joint_names": None,
        "meta": dict(meta or {}),
        "shards": [],
    }


def read_manifest(folder: Path) -> dict[str, Any] | None:
    """The manifest of a dataset folder (None if there is none yet)."""
    path = folder / MANIFEST_NAME
    if not path.is_file():
        return None
    try:
        manifest = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise DatasetError(
            f"{path}: unreadable manifest ({exc})", "restore it or delete the dataset folder"
        ) from None
    if manifest.get("format") != FORMAT_NAME:
        raise DatasetError(f"{path}: not a {FORMAT_NAME} manifest", "point at a dexonomy run folder")
    if manifest.get("schema_version") != SCHEMA_VERSION:
        raise DatasetError(
            f"{path}: schema version {manifest.get('schema_version')}, this dexonomy reads {SCHEMA_VERSION}",
            "use the dexonomy version that wrote it",
        )
    return manifest


def orphan_shards(folder: Path, manifest: Mapping[str, Any] | None) -> list[Path]:
    """Complete shards in ``folder`` that the manifest does not list (killed between the renames)."""
    listed = {s["file"] for s in (manifest or {}).get("shards", [])}
    return sorted(p for p in folder.glob("shard-*.npz") if SHARD_RE.match(p.name) and p.name not in listed)


def being_written(run_dir: str | os.PathLike[str]) -> bool:
    """Whether another process holds the writer lock of ``run_dir``'s dataset (a run in progress)."""
    import fcntl

    lock = Path(run_dir) / DATASET_DIRNAME / LOCK_NAME
    if not lock.is_file():
        return False
    fd = os.open(lock, os.O_RDWR)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        fcntl.flock(fd, fcntl.LOCK_UN)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


class DatasetWriter:
    """Writes one run's attempts, unit by unit, into ``RUN_DIR/dataset/``.

    Typical use by an orchestrator::

        with DatasetWriter(run_dir, meta={"hand": "allegro", ...}) as writer:
            for key in units:                       # UnitKey(object, scale, epoch, attempt)
                if writer.is_done(key):
                    continue                        # finished before a kill: skip
                grasps = run_pipeline(key)          # one Grasp per attempt, any outcome
                writer.add_unit(key, grasps, stats={...}, templates=new_templates)

    Args:
        run_dir: the run folder (the dataset goes to ``run_dir/dataset``), created if needed.
        meta: run description stored in the manifest when the dataset is created (hand, type,
            friction, seed, attempts_per_object_scale, object_scales, objects_dir, versions;
            see docs/dataset.md). On reopen the stored meta is kept; use :meth:`update_meta`.
        flush_units: commit after this many buffered units (1 = every unit is its own shard).
        flush_seconds: commit when the oldest buffered unit is this old (s).

    Raises:
        DatasetError: another process holds the dataset, or the folder is not a dataset.
    """

    def __init__(
        self,
        run_dir: str | os.PathLike[str],
        *,
        meta: Mapping[str, Any] | None = None,
        flush_units: int = 64,
        flush_seconds: float = 30.0,
    ) -> None:
        if flush_units < 1:
            raise DatasetError(f"flush_units is {flush_units}", "use 1 or more")
        self.folder = Path(run_dir) / DATASET_DIRNAME
        self.folder.mkdir(parents=True, exist_ok=True)
        self.flush_units = flush_units
        self.flush_seconds = flush_seconds
        self._lock_fd: int | None = None
        self._acquire_lock()
        try:
            self._manifest = self._recover(meta)
        except BaseException:
            self._release_lock()
            raise
        self._done: set[UnitKey] = {
            UnitKey.from_list(k) for s in self._manifest["shards"] for k in s["units"]
        }
        self._pending: list[UnitPayload] = []
        self._hand_state = {"hand": self._manifest["hand"], "joint_names": self._manifest["joint_names"]}
        self._pending_keys: set[UnitKey] = set()
        self._pending_since: float | None = None
        self._closed = False
        # this process's wall time, kept in the manifest at every commit (a killed process
        # counts up to its last commit): summarise_run's seconds_total sums every process
        self._session_start = time.monotonic()
        self._manifest.setdefault("sessions", []).append({"started": _now(), "seconds": 0.0})

    # ------------------------------------------------------------------ lock + recovery

    def _acquire_lock(self) -> None:
        import fcntl

        fd = os.open(self.folder / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise DatasetError(
                f"{self.folder} is being written by another process",
                "wait for it to finish, or write to another --out folder",
            ) from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._lock_fd = fd

    def _release_lock(self) -> None:
        if self._lock_fd is not None:
            import fcntl

            fcntl.flock(self._lock_fd, fcntl.LOCK_UN)
            os.close(self._lock_fd)
            self._lock_fd = None

    def _recover(self, meta: Mapping[str, Any] | None) -> dict[str, Any]:
        """Remove temporary files, adopt complete shards the manifest missed, return the manifest."""
        for tmp in self.folder.glob(TMP_PREFIX + "*"):
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
        manifest = read_manifest(self.folder)
        fresh = manifest is None
        if manifest is None:
            manifest = empty_manifest(meta)
        known = {tuple(k) for s in manifest["shards"] for k in s["units"]}
        adopted = False
        for path in orphan_shards(self.folder, manifest):
            cols = read_shard(path)
            keys = shard_units(cols)
            if any(tuple(k.to_list()) in known for k in keys):
                # Cannot happen with one writer; never let it create duplicates.
                path.rename(path.with_name(path.name + ".duplicate"))
                continue
            manifest["shards"].append(self._shard_entry(path.name, cols, path.read_bytes()))
            self._note_hand(manifest, cols)
            known.update(tuple(k.to_list()) for k in keys)
            adopted = True
        if fresh or adopted:
            self._write_manifest(manifest)
        return manifest

    # ------------------------------------------------------------------ manifest

    @staticmethod
    def _shard_entry(name: str, cols: Mapping[str, np.ndarray], data: bytes) -> dict[str, Any]:
        return {
            "file": name,
            "records": len(cols["id"]),
            "successes": int(np.count_nonzero(cols["success"])),
            "units": [k.to_list() for k in shard_units(cols)],
            "bytes": len(data),
            "sha256": hashlib.sha256(data).hexdigest(),
        }

    @staticmethod
    def _note_hand(manifest: dict[str, Any], cols: Mapping[str, np.ndarray]) -> None:
        """Set ``hand`` / ``joint_names`` of ``manifest`` from a shard; raise if they disagree."""
        names = [str(s) for s in cols["joint_names"]]
        hands = sorted({str(h) for h in cols["hand"]})
        if names and manifest["joint_names"] not in (None, names):
            raise DatasetError(
                f"records name joints {names[:3]}... but the dataset holds {manifest['joint_names'][:3]}...",
                "write one hand per run folder",
            )
        if hands and (len(hands) > 1 or manifest["hand"] not in (None, hands[0])):
            raise DatasetError(
                f"records of hands {hands} in a dataset of {manifest['hand']}",
                "write one hand per run folder",
            )
        if names:
            manifest["joint_names"] = names
        if hands:
            manifest["hand"] = hands[0]

    def _write_manifest(self, manifest: dict[str, Any]) -> None:
        manifest["updated"] = _now()
        sessions = manifest.get("sessions")
        if sessions and hasattr(self, "_session_start"):
            sessions[-1]["seconds"] = round(time.monotonic() - self._session_start, 3)
        atomic_write_bytes(
            self.folder / MANIFEST_NAME, json.dumps(manifest, indent=1, allow_nan=True).encode()
        )

    @property
    def manifest(self) -> dict[str, Any]:
        """A copy of the current manifest."""
        return json.loads(json.dumps(self._manifest))

    @property
    def meta(self) -> dict[str, Any]:
        """The run description stored in the manifest."""
        return dict(self._manifest["meta"])

    def update_meta(self, **values: Any) -> None:
        """Merge ``values`` into the stored meta and rewrite the manifest (atomically)."""
        self._check_open()
        self._manifest["meta"].update(values)
        self._write_manifest(self._manifest)

    # ------------------------------------------------------------------ units

    @property
    def done_keys(self) -> frozenset[UnitKey]:
        """Units committed to disk (they survive a kill; skip them on resume)."""
        return frozenset(self._done)

    def is_done(self, key: UnitKey) -> bool:
        """The unit is committed or buffered (either way, do not run it again in this process)."""
        return key in self._done or key in self._pending_keys

    @property
    def pending_units(self) -> int:
        return len(self._pending)

    def add_unit(
        self,
        key: UnitKey,
        grasps: Iterable[Any],
        *,
        stats: Mapping[str, Any] | None = None,
        templates: Sequence[Any] = (),
    ) -> bool:
        """Buffer one finished unit; commits the buffer when it is full or old enough.

        Args:
            key: the unit.
            grasps: one :class:`~dexonomy_core.records.Grasp` per attempt of the unit, whatever
                stage it reached (an empty unit is written too: it counts as an object tried).
            stats: the unit's plain-JSON extras (``stage_counts``: stage -> {"in", "out"},
                ``seconds_by_stage``: stage -> s, ``peak_rss_mb``); summed by ``summarise_run``.
            templates: templates evolved from this unit's grasps (GraspTemplate records).

        Returns:
            True if this call committed a shard.

        Raises:
            DatasetError: the unit was already written (or buffered), or its records are invalid.
        """
        self._check_open()
        if not isinstance(key, UnitKey):
            raise DatasetError(f"unit key {key!r} is a {type(key).__name__}", "pass a UnitKey")
        if self.is_done(key):
            raise DatasetError(
                f"unit {key.to_list()} is already in the dataset", "skip units in writer.done_keys on resume"
            )
        payload = UnitPayload(key, tuple(grasps), dict(stats or {}), tuple(templates))
        # validate now, so that a bad unit never poisons a later shard
        self._note_hand(self._hand_state, encode_units([payload]))
        self._pending.append(payload)
        self._pending_keys.add(key)
        if self._pending_since is None:
            self._pending_since = time.monotonic()
        if len(self._pending) >= self.flush_units or (
            time.monotonic() - self._pending_since >= self.flush_seconds
        ):
            self.flush()
            return True
        return False

    def flush(self) -> str | None:
        """Commit every buffered unit as one shard; returns its file name (None if nothing was buffered)."""
        self._check_open()
        if not self._pending:
            return None
        cols = encode_units(self._pending)
        data = shard_bytes(cols)
        seq = self._next_seq()
        name = shard_name(seq)
        manifest = json.loads(json.dumps(self._manifest))
        self._note_hand(manifest, cols)
        atomic_write_bytes(self.folder / name, data, self._space_estimate(len(data)))  # commit point
        entry = self._shard_entry(name, cols, data)
        entry["unit_timings"] = [
            {k: v for k, v in (u.stats or {}).items() if k in TIMING_STATS} for u in self._pending
        ]
        manifest["shards"].append(entry)
        self._write_manifest(manifest)
        self._manifest = manifest
        self._done.update(self._pending_keys)
        self._pending = []
        self._pending_keys = set()
        self._pending_since = None
        return name

    def _space_estimate(self, pending_bytes: int) -> str:
        """ ", about N MB for the remaining M units" from the shards so far and meta units_planned."""
        planned = self._manifest["meta"].get("units_planned")
        done = len(self._done) + len(self._pending)
        if not isinstance(planned, int) or planned <= done:
            return ""
        written = sum(int(s.get("bytes", 0)) for s in self._manifest["shards"]) + pending_bytes
        per_unit = written / max(done, 1)
        return f"; about {per_unit * (planned - done) / 1e6:.3g} MB more for the remaining {planned - done} units"

    def _next_seq(self) -> int:
        seqs = [
            int(m.group(1))
            for p in self.folder.iterdir()
            if (m := SHARD_RE.match(p.name.split(".duplicate")[0]))
        ]
        return max(seqs, default=-1) + 1

    # ------------------------------------------------------------------ lifecycle

    def _check_open(self) -> None:
        if self._closed:
            raise DatasetError(f"the writer of {self.folder} is closed", "open a new DatasetWriter")

    def close(self) -> None:
        """Commit what is buffered and release the lock; safe to call twice."""
        if self._closed:
            return
        try:
            if self.flush() is None and self._manifest.get("sessions"):
                self._write_manifest(self._manifest)  # this process's time, up to now
        finally:
            self._closed = True
            self._release_lock()

    def __enter__(self) -> DatasetWriter:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def __del__(self) -> None:  # a forgotten writer still releases its lock (buffer is not flushed)
        with contextlib.suppress(Exception):
            self._release_lock()
