"""docs/dataset.md's column table is generated from the schema, whose record columns take
their meaning from the records' own field docs."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from dexonomy_core.dataset.schema import COLUMNS
from dexonomy_core.records.base import field_docs
from dexonomy_core.records.grasp import Grasp, ValidationResult

REPO = Path(__file__).resolve().parents[2]


def test_the_column_table_in_the_docs_is_up_to_date() -> None:
    spec = importlib.util.spec_from_file_location(
        "docs_dataset_columns", REPO / "tools" / "docs_dataset_columns.py"
    )
    assert spec is not None and spec.loader is not None
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    text = (REPO / "docs" / "dataset.md").read_text()
    assert tool.updated(text) == text, "run python tools/docs_dataset_columns.py"


def test_record_columns_say_what_the_record_fields_say() -> None:
    assert COLUMNS["template"][2] == field_docs(Grasp)["template"].rstrip(".")
    assert COLUMNS["validation.sim_steps"][2] == field_docs(ValidationResult)["sim_steps"].rstrip(".")
    assert "DIRECTIONS" in COLUMNS["validation.displacement"][2]


def test_field_docs_reads_continuation_lines_and_plain_backticks() -> None:
    class Sample:
        """A thing.

        Attributes:
            a: first line
                second line with ``code`` and :class:`~pkg.Name`.
            b: short.

        Other:
            c: not an attribute.
        """

    assert field_docs(Sample) == {"a": "first line second line with `code` and `pkg.Name`.", "b": "short."}
