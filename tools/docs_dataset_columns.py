"""Write the shard-column table of docs/dataset.md from dexonomy_core.dataset.schema.COLUMNS
(the record fields' own docs): ``python tools/docs_dataset_columns.py``."""

from __future__ import annotations

import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DOC = REPO / "docs" / "dataset.md"
BLOCK = re.compile(r"(<!-- columns:start[^>]*-->\n).*?(\n<!-- columns:end -->)", re.S)


def updated(text: str) -> str:
    from dexonomy_core.dataset.schema import columns_markdown

    if not BLOCK.search(text):
        raise SystemExit(f"{DOC}: no <!-- columns:start --> ... <!-- columns:end --> block")
    return BLOCK.sub(lambda m: m.group(1) + columns_markdown() + m.group(2), text)


def main() -> None:
    text = DOC.read_text()
    new = updated(text)
    if new != text:
        DOC.write_text(new)
        print(f"wrote {DOC}")
    else:
        print(f"{DOC} is up to date")


if __name__ == "__main__":
    sys.path.insert(0, str(REPO))
    main()
