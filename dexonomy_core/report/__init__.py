"""``dexonomy report``: a static HTML page with figures of a run or a build (matplotlib)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Report:
    """What :func:`write_report` wrote.

    Attributes:
        page: the HTML page.
        figures: figure name -> its PNG.
        notes: figures left out, and why (e.g. the contact sheet without an OpenGL renderer).
    """

    page: Path
    figures: dict[str, Path] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def write_report(source: str | Path, out: str | Path, *, contact_sheet: bool = True) -> Report:
    """Write ``out/index.html`` and its PNG figures for a run or build folder: GSR per type beside
    the paper's group numbers, an object x scale success map, CLN and PD distributions,
    throughput over time, and the contact sheet of each type's best grasp.

    Raises:
        ConfigError: ``source`` is not a run or build folder.
    """
    from dexonomy_core.build import is_build, summarise_build
    from dexonomy_core.dataset import summarise_run
    from dexonomy_core.errors import DexonomyError
    from dexonomy_core.report import figures as F
    from dexonomy_core.report.collect import collect
    from dexonomy_core.report.page import write_page

    source, out = Path(source), Path(out)
    data = collect(source)
    out.mkdir(parents=True, exist_ok=True)
    summary = summarise_build(source) if is_build(source) else summarise_run(source)
    figs = {
        "GSR per grasp type": F.gsr_by_type(data, out / "gsr_by_type.png"),
        "success per object and scale": F.success_heatmap(data, out / "success_by_object_scale.png"),
        "contacts and penetration of the successes": F.contact_distributions(data, out / "contacts.png"),
        "throughput": F.throughput(data, out / "throughput.png"),
    }
    notes = []
    if contact_sheet:
        from dexonomy_core.render.gallery import render_run

        for hand, runs in data.runs.items():
            try:
                rendered = render_run(runs, out / f"gallery_{hand}")
            except DexonomyError as exc:
                notes.append(f"contact sheet of {hand} left out: {exc}")
                continue
            if rendered.sheet is not None:
                figs[f"best grasp per type ({hand})"] = rendered.sheet
    title = f"dexonomy report: {source.name}"
    page = write_page(out, title, summary, data, figs)
    return Report(page=page, figures=figs, notes=notes)
