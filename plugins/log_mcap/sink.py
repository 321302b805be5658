"""The MCAP sink: one ``.mcap`` file per run, a channel per stage, Foxglove transforms and scenes.

File layout (all channels JSON-encoded, every schema a JSON Schema):

==================================== ============================ ==========================================
topic                                schema                       one message per
==================================== ============================ ==========================================
``/stages/<kind>/<name>``            ``dexonomy.StageRecord.<kind>`` logged record or drop of that stage
``/stages/<kind>/<name>/summary``    ``dexonomy.StageSummary``    stage run: counts, per-filter reasons, timings
``/tf``                              ``foxglove.FrameTransform``  pose of ``object/<id>`` and ``hand/<id>``
                                                                  in ``world`` for every logged record
``/scene``                           ``foxglove.SceneUpdate``     stage run: an entity per hand and object
==================================== ============================ ==========================================

Metadata records: ``dexonomy.run`` (run id, seed, start time, sample size, the whole config as
JSON, versions as JSON) and ``dexonomy.versions`` (one key per package). What each stage sends is
decided once, in :func:`dexonomy_core.logging.make_stage_log` (array batches: counts and a
bounded sample; per-item batches: every record). NaN and infinities are written as ``null``
(strict JSON, so Foxglove can read every message).

Frames: for an alignment candidate the hand root is the world origin (the stage's frame) and the
object is at ``T_hand_obj``; for refined grasps and grasps the object is at ``T_world_obj`` and
the hand root at the grasp pose's ``root_pose``.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import IO, Any

import numpy as np
from dexonomy_plugins.log_mcap import foxglove
from pydantic import BaseModel, ConfigDict

from dexonomy_core.errors import ConfigError, DexonomyError
from dexonomy_core.logging.run import RunInfo
from dexonomy_core.logging.sink import StageLog
from dexonomy_core.records import (
    AlignmentCandidate,
    Grasp,
    GraspTemplate,
    Record,
    RefinedGrasp,
)
from dexonomy_core.so3 import IDENTITY_POSE

PROFILE = "dexonomy"
RUN_METADATA = "dexonomy.run"
VERSIONS_METADATA = "dexonomy.versions"
TF_TOPIC = "/tf"
SCENE_TOPIC = "/scene"

KEPT_RECORD: dict[str, type[Record]] = {
    "align": AlignmentCandidate,
    "refine": RefinedGrasp,
    "validate": Grasp,
    "evolve": GraspTemplate,
}
"""Record class of the items each stage kind keeps."""
DROPPED_RECORD: dict[str, type[Record]] = {
    "align": AlignmentCandidate,
    "refine": RefinedGrasp,
    "validate": Grasp,
    "evolve": Grasp,
}
"""Record class a drop of each stage kind may carry."""


class McapOptions(BaseModel):
    """Options of the MCAP sink (``config["mcap"]`` of the run).

    Attributes:
        compression: chunk compression, ``zstd`` (default), ``lz4`` or ``none``.
        scene: also write Foxglove transforms and scene entities.
        file_name: file name in the run folder; ``{run_id}`` is replaced (default
            ``"{run_id}.mcap"``). An existing file is never overwritten: a suffix is added.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    compression: str = "zstd"
    scene: bool = True
    file_name: str = "{run_id}.mcap"


def strict_json(value: Any) -> Any:
    """``value`` with every non-finite float replaced by None (JSON has no NaN)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict_json(v) for v in value]
    return value


def _dumps(value: Any) -> bytes:
    return json.dumps(strict_json(value), allow_nan=False, separators=(",", ":")).encode()


def stage_record_schema(kind: str) -> dict[str, Any]:
    """JSON Schema of the messages on ``/stages/<kind>/<name>``."""
    options: list[dict[str, Any]] = []
    for cls in (KEPT_RECORD.get(kind), DROPPED_RECORD.get(kind)):
        if cls is not None and cls.record_schema_name() not in [o.get("title") for o in options]:
            sub = cls.json_schema()
            sub.pop("$schema", None)
            options.append(sub)
    record_schema: dict[str, Any] = {"anyOf": [*options, {"type": "object"}, {"type": "null"}]}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": f"dexonomy.StageRecord.{kind}",
        "type": "object",
        "properties": {
            "stage": {"type": "string", "description": "kind:name"},
            "epoch": {"type": "integer"},
            "id": {"type": "string"},
            "kept": {"type": "boolean"},
            "reason": {"type": "string", "description": "why it was dropped; empty when kept"},
            "filter": {"type": "string"},
            "record_type": {"type": "string"},
            "record": record_schema,
        },
        "required": ["stage", "epoch", "id", "kept", "reason", "filter", "record_type", "record"],
    }


STAGE_SUMMARY_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "dexonomy.StageSummary",
    "type": "object",
    "properties": {
        "stage": {"type": "string"},
        "kind": {"type": "string"},
        "name": {"type": "string"},
        "epoch": {"type": "integer"},
        "n_in": {"type": "integer"},
        "n_out": {"type": "integer"},
        "seconds": {"type": ["number", "null"]},
        "removed_by": {"type": "object", "additionalProperties": {"type": "integer"}},
        "filters": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "name": {"type": "string"},
                    "reason": {"type": "string"},
                    "n_in": {"type": "integer"},
                    "removed": {"type": "integer"},
                },
                "required": ["name", "reason", "n_in", "removed"],
            },
        },
        "sampled": {"type": "boolean"},
        "sample_size": {"type": ["integer", "null"]},
        "logged_records": {"type": "integer"},
        "logged_drops": {"type": "integer"},
        "timings": {"type": "object", "additionalProperties": {"type": ["number", "null"]}},
    },
    "required": ["stage", "kind", "name", "epoch", "n_in", "n_out", "removed_by", "filters", "sampled"],
}


def _poses_of(record: Any) -> tuple[np.ndarray, np.ndarray] | None:
    """(T_world_hand, T_world_obj) of a record that has poses, else None."""
    if isinstance(record, AlignmentCandidate):
        return IDENTITY_POSE, record.T_hand_obj
    if isinstance(record, (RefinedGrasp, Grasp)):
        hand = record.grasp.root_pose if record.grasp is not None else IDENTITY_POSE
        return hand, record.T_world_obj
    return None


def _scale_of(record: Any) -> float:
    value = getattr(record, "object_scale", None)
    return value if isinstance(value, float) and math.isfinite(value) else 0.05


class McapSink:
    """Writes one MCAP file per run (see the module docstring for its layout).

    Args:
        options: sink options (a mapping is validated; unknown keys raise ConfigError).
    """

    name = "mcap"

    def __init__(self, options: McapOptions | dict[str, Any] | None = None) -> None:
        if isinstance(options, McapOptions):
            self.options = options
        else:
            from pydantic import ValidationError

            try:
                self.options = McapOptions.model_validate(dict(options or {}))
            except ValidationError as exc:
                first = exc.errors()[0]
                where = ".".join(str(p) for p in first["loc"])
                raise ConfigError(
                    f"mcap sink option {where!r}: {first['msg']}",
                    f"valid options: {', '.join(McapOptions.model_fields)}",
                ) from None
        if self.options.compression not in ("zstd", "lz4", "none"):
            raise ConfigError(
                f"mcap sink compression {self.options.compression!r} is not known", "use zstd, lz4 or none"
            )
        self.path: Path | None = None
        self._file: IO[bytes] | None = None
        self._writer: Any = None
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._last_ns = 0
        self.messages_written = 0

    @classmethod
    def from_run(cls, run: RunInfo) -> McapSink:
        """The registered factory: options from ``run.config["mcap"]`` (if any)."""
        return cls(dict(run.config.get("mcap", {}) or {}))

    # ------------------------------------------------------------------ lifecycle

    def open(self, run: RunInfo) -> None:
        from mcap.writer import CompressionType, Writer

        if self._writer is not None:
            return
        run.run_dir.mkdir(parents=True, exist_ok=True)
        base = self.options.file_name.format(run_id=run.run_id)
        path = run.run_dir / base
        k = 1
        while path.exists():
            path = run.run_dir / f"{Path(base).stem}-{k}{Path(base).suffix or '.mcap'}"
            k += 1
        self.path = path
        compression = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}
        self._file = open(path, "wb")  # noqa: SIM115 (closed in close())
        self._writer = Writer(self._file, compression=compression[self.options.compression])
        from dexonomy_core import __version__

        self._writer.start(profile=PROFILE, library=f"dexonomy {__version__}")
        versions = run.versions
        self._writer.add_metadata(
            RUN_METADATA,
            {
                "run_id": run.run_id,
                "run_dir": str(run.run_dir),
                "seed": str(run.seed),
                "started": run.started,
                "log_sample_size": str(run.log_sample_size),
                "config": json.dumps(strict_json(dict(run.config)), sort_keys=True),
                "versions": json.dumps(versions, sort_keys=True),
            },
        )
        self._writer.add_metadata(VERSIONS_METADATA, {k: str(v) for k, v in versions.items()})

    def close(self) -> None:
        if self._writer is not None:
            self._writer.finish()
            self._writer = None
        if self._file is not None:
            self._file.close()
            self._file = None

    # ------------------------------------------------------------------ writing

    def _channel(self, topic: str, schema_name: str, schema: dict[str, Any]) -> int:
        if topic not in self._channels:
            if schema_name not in self._schemas:
                self._schemas[schema_name] = self._writer.register_schema(
                    name=schema_name, encoding="jsonschema", data=json.dumps(schema).encode()
                )
            self._channels[topic] = self._writer.register_channel(
                topic=topic, message_encoding="json", schema_id=self._schemas[schema_name]
            )
        return self._channels[topic]

    def _now(self) -> int:
        self._last_ns = max(time.time_ns(), self._last_ns + 1)
        return self._last_ns

    def _write(self, channel: int, payload: Any, ns: int) -> None:
        self._writer.add_message(channel_id=channel, log_time=ns, publish_time=ns, data=_dumps(payload))
        self.messages_written += 1

    def write_stage(self, log: StageLog) -> None:
        if self._writer is None:
            raise DexonomyError("the mcap sink was written to before open()", "open it with the run first")
        topic = f"/stages/{log.kind}/{log.name}"
        rec_ch = self._channel(topic, f"dexonomy.StageRecord.{log.kind}", stage_record_schema(log.kind))
        sum_ch = self._channel(f"{topic}/summary", "dexonomy.StageSummary", STAGE_SUMMARY_SCHEMA)
        ns = self._now()
        self._write(sum_ch, log.summary(), ns)
        items: list[tuple[str, bool, str, str, Any]] = []
        for r in log.records:
            items.append((getattr(r, "id", getattr(r, "name", "")), True, "", "", r))
        for d in log.drops:
            items.append((d.id, False, d.reason, d.filter, d.record))
        for item_id, kept, reason, filt, rec in items:
            self._write(
                rec_ch,
                {
                    "stage": log.stage,
                    "epoch": log.epoch,
                    "id": item_id,
                    "kept": kept,
                    "reason": reason,
                    "filter": filt,
                    "record_type": type(rec).__name__ if rec is not None else "",
                    "record": rec.to_dict() if isinstance(rec, Record) else None,
                },
                self._now(),
            )
        if self.options.scene:
            self._write_scene(log, items)

    def _write_scene(self, log: StageLog, items: list[tuple[str, bool, str, str, Any]]) -> None:
        tf_ch = self._channel(TF_TOPIC, foxglove.FRAME_TRANSFORM, foxglove.FRAME_TRANSFORM_SCHEMA)
        entities = []
        ns = self._now()
        for item_id, kept, reason, _filt, rec in items:
            poses = _poses_of(rec)
            if poses is None:
                continue
            T_world_hand, T_world_obj = poses
            hand_frame, obj_frame = f"hand/{log.stage}/{item_id}", f"object/{log.stage}/{item_id}"
            self._write(tf_ch, foxglove.frame_transform(ns, "world", hand_frame, T_world_hand), self._now())
            self._write(tf_ch, foxglove.frame_transform(ns, "world", obj_frame, T_world_obj), self._now())
            s = _scale_of(rec)
            side = 2.0 * s / math.sqrt(3.0)  # a cube of the object's AABB diagonal
            contacts = []
            for c in getattr(rec, "contacts", ()) or ():
                point = getattr(c, "point_obj", None)
                if point is None:
                    continue
                touching = math.isfinite(c.distance) and abs(c.distance) < 0.002
                rgba = foxglove.color(0.1, 0.9, 0.2) if touching else foxglove.color(0.9, 0.2, 0.1)
                contacts.append(foxglove.sphere(point, 0.005, rgba))
            meta = {"stage": log.stage, "id": item_id, "kept": str(kept), "reason": reason}
            for attr in ("object_id", "template", "grasp_type"):
                if getattr(rec, attr, None):
                    meta[attr] = str(getattr(rec, attr))
            entities.append(
                foxglove.entity(
                    ns,
                    obj_frame,
                    f"{log.stage}/{item_id}/object",
                    metadata=meta,
                    spheres=[
                        foxglove.sphere(np.zeros(3), side, foxglove.color(0.8, 0.8, 0.8, 0.4)),
                        *contacts,
                    ],
                )
            )
            hand_rgba = foxglove.color(0.2, 0.4, 0.9, 0.8) if kept else foxglove.color(0.5, 0.5, 0.5, 0.5)
            entities.append(
                foxglove.entity(
                    ns,
                    hand_frame,
                    f"{log.stage}/{item_id}/hand",
                    metadata=meta,
                    cubes=[foxglove.cube((0.08, 0.08, 0.015), hand_rgba)],
                    texts=[foxglove.text(f"{item_id} {'kept' if kept else reason}")],
                )
            )
        if entities:
            scene_ch = self._channel(SCENE_TOPIC, foxglove.SCENE_UPDATE, foxglove.SCENE_UPDATE_SCHEMA)
            self._write(scene_ch, {"deletions": [], "entities": entities}, self._now())
