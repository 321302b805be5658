"""A third-party exporter plugs in through ``dexonomy_register_exporters`` like the built-in one."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from factory import make_grasp

from dexonomy_core import plugins
from dexonomy_core.dataset import DatasetWriter, UnitKey, load_run
from dexonomy_core.errors import UnknownNameError
from dexonomy_core.export import ExportReport, export
from dexonomy_core.hookspecs import hookimpl


def _csv_exporter(run, out_dir, *, objects_dir=None, successes_only=True, overwrite=False, hand=None):
    """One CSV row per grasp: id, object, scale, grasp root position."""
    ds = load_run(run)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    report = ExportReport(out)
    path = out / "grasps.csv"
    with path.open("w", newline="") as f:
        rows = csv.writer(f)
        for g in ds.grasps():
            if successes_only and not g.success:
                report.skipped[g.id] = "not a success"
                continue
            rows.writerow([g.id, g.object_id, g.object_scale, *g.grasp.root_pose[:3]])
            report.ids.append(g.id)
    report.files.append(path)
    return report


class CsvPlugin:
    @hookimpl
    def dexonomy_register_exporters(self, registry):
        registry.add("csv_poses", _csv_exporter)


def test_a_third_party_exporter_is_picked_by_name(tmp_path: Path) -> None:
    pm = plugins.new_plugin_manager()
    pm.register(CsvPlugin(), name="csv_plugin")
    regs = plugins.collect_registries(pm)
    assert regs.exporters.entry("csv_poses").source == "csv_plugin"
    with DatasetWriter(tmp_path / "run") as w:
        w.add_unit(UnitKey("box", 0.08), [make_grasp(i, success=i != 1) for i in range(3)])
    report = export("csv_poses", tmp_path / "run", tmp_path / "out", exporters=regs.exporters)
    rows = list(csv.reader((tmp_path / "out" / "grasps.csv").open()))
    assert [r[0] for r in rows] == report.ids == ["a0", "a2"] and report.skipped == {"a1": "not a success"}


def test_an_unknown_format_names_the_registered_ones(tmp_path: Path) -> None:
    with pytest.raises(UnknownNameError, match="dexgraspbench"):
        export("dexgrasbench", tmp_path / "run", tmp_path / "out")
