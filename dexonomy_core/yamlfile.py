"""Reading a YAML mapping with one-line errors (hand descriptions, grasp-type files, templates).

Every data file of the framework is a YAML mapping validated by a pydantic model; the reading
part and its errors are the same for all of them: the file cannot be read, the YAML has a
syntax error (reported with line and column), or the document is not a mapping.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from dexonomy_core.errors import DexonomyError


def read_yaml_mapping(
    path: str | Path,
    error: type[DexonomyError],
    *,
    what: str,
    unreadable_fix: str = "check the path",
    mapping_fix: str,
) -> dict[str, Any]:
    """The mapping of a YAML file.

    Args:
        path: the file.
        error: the DexonomyError subclass to raise.
        what: what the file is, for the messages (``"hand description"``).
        unreadable_fix: what to do when the file cannot be read.
        mapping_fix: what to do when the document is not a mapping.

    Raises:
        error: one line naming the file (and the line and column of a syntax error).
    """
    import yaml

    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise error(f"{path}: cannot read the {what} ({exc.strerror or exc})", unreadable_fix) from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise error(f"{path}: YAML syntax error{where}: {problem}", "fix the YAML syntax there") from None
    if not isinstance(data, dict):
        raise error(f"{path}: the {what} must be a YAML mapping, got {type(data).__name__}", mapping_fix)
    return data
