"""Prepare many objects: parallel processes, content-hash cache, failure log, resumable.

Each object is written under ``OBJECTS_DIR/.tmp/`` and renamed into place when complete, so a
killed run loses only the objects in flight and a new run skips every finished one (same source
bytes and parameters). A failure never stops the batch: it goes to ``OBJECTS_DIR/failures.jsonl``
with the source path and a reason; a worker process that crashes is retried alone once, then
recorded.
"""

from __future__ import annotations

import errno
import json
import os
import shutil
import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dexonomy_core.errors import ObjectError
from dexonomy_core.objects import folder as layout
from dexonomy_core.objects.cache import cached_info, file_sha256, is_up_to_date, params_hash
from dexonomy_core.objects.mesh_io import MESH_SUFFIXES
from dexonomy_core.objects.prepare import PrepareParams, base_object_id, clash_suffix
from dexonomy_core.workers import exit_with_parent


@dataclass(frozen=True)
class Job:
    """One source to prepare under one id."""

    source: Path
    object_id: str
    sha256: str


@dataclass
class BatchResult:
    """What a batch did: one record per source (``status`` ok / cached / failed)."""

    records: list[dict[str, Any]] = field(default_factory=list)

    @property
    def failed(self) -> list[dict[str, Any]]:
        return [r for r in self.records if r["status"] == "failed"]

    @property
    def ok(self) -> list[dict[str, Any]]:
        return [r for r in self.records if r["status"] == "ok"]

    @property
    def cached(self) -> list[dict[str, Any]]:
        return [r for r in self.records if r["status"] == "cached"]


def find_inputs(inputs: Iterable[str | os.PathLike[str]]) -> tuple[list[Path], list[dict[str, Any]]]:
    """Expand the command's INPUT arguments into mesh files.

    Files are taken as given (a wrong type fails later, with its reason); folders are searched
    recursively for :data:`~dexonomy_core.objects.mesh_io.MESH_SUFFIXES`.

    Returns:
        ``(files, failures)``: sorted unique files, and failure records for inputs that do not
        exist or folders without any mesh.
    """
    files: dict[str, Path] = {}
    failures: list[dict[str, Any]] = []
    for raw in inputs:
        path = Path(raw)
        if path.is_dir():
            found = [
                p for p in path.rglob("*") if p.is_file() and p.suffix.lower().lstrip(".") in MESH_SUFFIXES
            ]
            if not found:
                failures.append(
                    _failure(path, None, f"{path}: no mesh files ({', '.join(MESH_SUFFIXES)}) in this folder")
                )
            for p in found:
                files.setdefault(str(p.resolve()), p)
        elif path.is_file():
            files.setdefault(str(path.resolve()), path)
        else:
            failures.append(_failure(path, None, f"{path}: no such file or folder"))
    return [files[k] for k in sorted(files)], failures


def assign_ids(sources: list[Path], objects_dir: Path) -> list[Job]:
    """Give every source its folder id (see :func:`~dexonomy_core.objects.prepare.base_object_id`).

    An id already used earlier in this batch, or by an existing folder prepared from another
    file with other content, gets ``-<8 hex>`` (a hash of the source path) appended.
    """
    taken: set[str] = set()
    jobs = []
    for source in sources:
        sha = file_sha256(source)
        object_id = base_object_id(source)
        clash = object_id in taken
        if not clash:
            info = cached_info(objects_dir / object_id)
            if info is not None:
                recorded = info.get("source", {})
                clash = recorded.get("sha256") != sha and recorded.get("path") != str(source.resolve())
        if clash:
            object_id = f"{object_id}-{clash_suffix(source)}"
        taken.add(object_id)
        jobs.append(Job(source=source, object_id=object_id, sha256=sha))
    return jobs


def _failure(source: Path, object_id: str | None, reason: str) -> dict[str, Any]:
    return {
        "status": "failed",
        "source": str(source.resolve()) if source.exists() else str(source),
        "id": object_id,
        "reason": reason,
        "time": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }


def run_job(
    source: str,
    objects_dir: str,
    object_id: str,
    params: dict[str, Any],
    sha256: str,
    accept_repairs: bool = False,
) -> dict[str, Any]:
    """Prepare one object and return its record; never raises (worker-process entry point)."""
    from dexonomy_core.objects.prepare import prepare_object

    params.pop("pipeline_version", None)
    try:
        record = prepare_object(
            Path(source),
            Path(objects_dir),
            object_id,
            PrepareParams(**params),
            source_sha256=sha256,
            accept_repairs=accept_repairs,
        )
        record["source"] = str(Path(source).resolve())
        return record
    except ObjectError as exc:
        return _failure(Path(source), object_id, str(exc))
    except OSError as exc:
        if exc.errno not in (errno.ENOSPC, errno.EDQUOT):
            return _internal_error(source, object_id, exc)
        free = shutil.disk_usage(objects_dir).free if Path(objects_dir).exists() else 0
        return _failure(
            Path(source),
            object_id,
            f"{objects_dir}: no space left on the device to write {object_id} ({free / 1e6:.3g} MB free; it needs "
            f"about {(2e6 + Path(source).stat().st_size) / 1e6:.2g} MB: up to 2 MB plus a cleaned copy of the source) — "
            "free some space, then run the same command again (finished objects are kept)",
        )
    except MemoryError:
        return _failure(
            Path(source), object_id, f"{source}: ran out of memory — try fewer --jobs or a smaller mesh"
        )
    except Exception as exc:
        return _internal_error(source, object_id, exc)


def _internal_error(source: str, object_id: str, exc: BaseException) -> dict[str, Any]:
    where = traceback.extract_tb(exc.__traceback__)[-1]
    return _failure(
        Path(source),
        object_id,
        f"{source}: internal error {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''} "
        f"(at {Path(where.filename).name}:{where.lineno}) — report this mesh",
    )


def _init_worker() -> None:
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    exit_with_parent()  # a killed batch leaves no CoACD running on


def prepare_batch(
    inputs: Iterable[str | os.PathLike[str]],
    objects_dir: str | os.PathLike[str],
    params: PrepareParams | None = None,
    jobs: int | None = None,
    force: bool = False,
    on_start: Callable[[int], None] | None = None,
    on_record: Callable[[dict[str, Any]], None] | None = None,
    in_process: bool = False,
    accept_repairs: bool = False,
) -> BatchResult:
    """Prepare every input into ``objects_dir`` (see the module docstring).

    Args:
        inputs: mesh files or folders (searched recursively).
        objects_dir: output folder.
        params: preparation parameters.
        jobs: worker processes (default: the machine's cores).
        force: redo objects the cache says are finished.
        on_start: called once with the number of sources to process.
        on_record: called with each source's record as it finishes (progress).
        in_process: run in this process, one after another (tests, debugging).
        accept_repairs: keep objects whose repairs change the shape past the thresholds
            (:func:`~dexonomy_core.objects.prepare.shape_changes`) instead of failing them.

    Returns:
        One record per input source, and per input path that was refused before loading.
    """
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool
    from multiprocessing import get_context

    params = params or PrepareParams()
    objects_dir = Path(objects_dir)
    objects_dir.mkdir(parents=True, exist_ok=True)
    layout.clean_stale_tmp(objects_dir)
    sources, early_failures = find_inputs(inputs)
    jobs_list = assign_ids(sources, objects_dir)
    digest = params_hash(params.to_json())
    result = BatchResult()
    if on_start:
        on_start(len(jobs_list) + len(early_failures))

    def emit(record: dict[str, Any]) -> None:
        result.records.append(record)
        if on_record:
            on_record(record)

    for record in early_failures:
        emit(record)
    todo: list[Job] = []
    for job in jobs_list:
        if not force and is_up_to_date(objects_dir / job.object_id, job.sha256, digest):
            emit({"status": "cached", "source": str(job.source.resolve()), "id": job.object_id})
        else:
            todo.append(job)

    def args(job: Job) -> tuple[str, str, str, dict[str, Any], str, bool]:
        return (
            str(job.source),
            str(objects_dir),
            job.object_id,
            params.to_json(),
            job.sha256,
            accept_repairs,
        )

    if in_process:
        for job in todo:
            emit(run_job(*args(job)))
    else:
        workers = max(1, min(jobs or os.cpu_count() or 1, len(todo) or 1))
        crashed: list[Job] = []
        if todo:
            with ProcessPoolExecutor(
                max_workers=workers, mp_context=get_context("spawn"), initializer=_init_worker
            ) as pool:
                futures = {pool.submit(run_job, *args(job)): job for job in todo}
                for future in as_completed(futures):
                    try:
                        emit(future.result())
                    except BrokenProcessPool:
                        crashed.append(futures[future])
        for job in crashed:  # alone, so one bad mesh cannot take others down with it
            try:
                with ProcessPoolExecutor(
                    max_workers=1, mp_context=get_context("spawn"), initializer=_init_worker
                ) as pool:
                    emit(pool.submit(run_job, *args(job)).result())
            except BrokenProcessPool:
                emit(
                    _failure(
                        job.source,
                        job.object_id,
                        f"{job.source}: the worker process crashed (native library fault) — report this mesh",
                    )
                )

    write_failures(
        objects_dir,
        result,
        processed={str(s.resolve()) for s in sources} | {r["source"] for r in early_failures},
    )
    layout.clean_stale_tmp(objects_dir)
    return result


def write_failures(objects_dir: Path, result: BatchResult, processed: set[str]) -> None:
    """Rewrite ``failures.jsonl``: earlier entries of sources not in this batch, plus this batch's."""
    kept = [r for r in layout.read_failures(objects_dir) if r.get("source") not in processed]
    records = kept + result.failed
    path = objects_dir / layout.FAILURES
    if not records:
        path.unlink(missing_ok=True)
        return
    tmp = path.with_suffix(f".jsonl.{os.getpid()}.tmp")
    tmp.write_text("".join(json.dumps(r, sort_keys=True) + "\n" for r in records))
    os.replace(tmp, path)
