"""Content-hash cache: an object is redone only if its source bytes or the parameters changed."""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from dexonomy_core.objects.folder import INFO_PREPARED, SCHEMA_VERSION


def file_sha256(path: str | os.PathLike[str]) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def params_hash(params: dict[str, Any]) -> str:
    """Short stable hash of the parameters that shape the output (JSON, sorted keys)."""
    text = json.dumps({"schema": SCHEMA_VERSION, **params}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def cached_info(object_dir: Path) -> dict[str, Any] | None:
    """``info/prepared.json`` of a complete folder, else None."""
    path = object_dir / INFO_PREPARED
    if not path.is_file():
        return None
    try:
        return dict(json.loads(path.read_text()))
    except (OSError, json.JSONDecodeError):
        return None


def is_up_to_date(object_dir: Path, source_sha256: str, params_digest: str) -> bool:
    """True when ``object_dir`` holds a finished object of these source bytes and parameters."""
    info = cached_info(object_dir)
    return bool(
        info
        and info.get("schema_version") == SCHEMA_VERSION
        and info.get("source", {}).get("sha256") == source_sha256
        and info.get("params_hash") == params_digest
    )
