"""Read back what the MCAP sink wrote, with the ``mcap`` library's own reader."""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass
class McapContents:
    """Everything in one dexonomy MCAP file, decoded.

    Attributes:
        profile: the file header's profile (``"dexonomy"``).
        schemas: schema name -> (encoding, decoded JSON schema).
        channels: topic -> (message encoding, schema name).
        messages: topic -> decoded JSON messages, in log-time order.
        metadata: metadata record name -> its key/value map.
        message_count: total messages (from the file's statistics).
        truncated: the file ends early (its writer was killed): everything up to the last
            complete chunk was read.
    """

    profile: str = ""
    schemas: dict[str, tuple[str, Any]] = field(default_factory=dict)
    channels: dict[str, tuple[str, str]] = field(default_factory=dict)
    messages: dict[str, list[Any]] = field(default_factory=lambda: defaultdict(list))
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    message_count: int = 0
    truncated: bool = False


def read_mcap(path: Path | str) -> McapContents:
    """Decode a dexonomy MCAP file (JSON channels) into :class:`McapContents`.

    A file whose writer was killed has no summary and ends mid-record: it is read record by
    record up to the damage (``truncated`` is then True).
    """
    from mcap.exceptions import McapError

    try:
        return _read_complete(path)
    except (McapError, EOFError, ValueError):
        return _read_truncated(path)


def _read_truncated(path: Path | str) -> McapContents:
    from mcap.records import Channel, Header, Message, Metadata, Schema
    from mcap.stream_reader import StreamReader

    out = McapContents(truncated=True)
    schemas: dict[int, str] = {}
    topics: dict[int, str] = {}
    with open(path, "rb") as f:
        try:
            for record in StreamReader(f).records:
                if isinstance(record, Header):
                    out.profile = record.profile
                elif isinstance(record, Schema):
                    schemas[record.id] = record.name
                    out.schemas[record.name] = (
                        record.encoding,
                        json.loads(record.data) if record.data else None,
                    )
                elif isinstance(record, Channel):
                    topics[record.id] = record.topic
                    out.channels[record.topic] = (record.message_encoding, schemas.get(record.schema_id, ""))
                elif isinstance(record, Message):
                    out.messages[topics[record.channel_id]].append(json.loads(record.data))
                    out.message_count += 1
                elif isinstance(record, Metadata):
                    out.metadata[record.name] = dict(record.metadata)
        except Exception:  # the damaged tail: what came before it is kept
            pass
    return out


def _read_complete(path: Path | str) -> McapContents:
    from mcap.reader import make_reader

    out = McapContents()
    with open(path, "rb") as f:
        reader = make_reader(f)
        out.profile = reader.get_header().profile
        summary = reader.get_summary()
        if summary is not None:
            for schema in summary.schemas.values():
                out.schemas[schema.name] = (schema.encoding, json.loads(schema.data) if schema.data else None)
            for ch in summary.channels.values():
                name = summary.schemas[ch.schema_id].name if ch.schema_id in summary.schemas else ""
                out.channels[ch.topic] = (ch.message_encoding, name)
            if summary.statistics is not None:
                out.message_count = summary.statistics.message_count
        for _schema, channel, message in reader.iter_messages(log_time_order=True):
            out.messages[channel.topic].append(json.loads(message.data))
        for meta in reader.iter_metadata():
            out.metadata[meta.name] = dict(meta.metadata)
    return out
