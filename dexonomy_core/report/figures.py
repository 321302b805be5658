"""The report's figures (matplotlib, written as PNG files)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from dexonomy_core.report.collect import ReportData
from dexonomy_core.report.paper import PAPER_GROUP_GSR

GROUP_COLOURS = {"power": "#c0504d", "intermediate": "#9bbb59", "precision": "#4f81bd", None: "#7f7f7f"}


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig: Any, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    _plt().close(fig)
    return path


def gsr_by_type(data: ReportData, path: Path) -> Path:
    """GSR of each grasp type (bars coloured by group) beside the paper's group GSRs (lines)."""
    from dexonomy_core.taxonomy import default_taxonomy

    tax = default_taxonomy()
    plt = _plt()
    slugs = sorted(data.by_type, key=lambda s: (_number(tax, s), s))
    gsr = [data.by_type[s][1] / data.by_type[s][0] if data.by_type[s][0] else 0.0 for s in slugs]
    groups = [_group(tax, s) for s in slugs]
    fig, ax = plt.subplots(figsize=(max(6, 0.32 * len(slugs) + 2), 4))
    ax.bar(range(len(slugs)), [100 * g for g in gsr], color=[GROUP_COLOURS.get(g, "#7f7f7f") for g in groups])
    paper = PAPER_GROUP_GSR.get(data.friction, {})
    for group, value in paper.items():
        if group in groups:
            ax.axhline(
                100 * value, color=GROUP_COLOURS[group], linestyle="--", linewidth=1, label=f"paper {group}"
            )
    ax.set_xticks(range(len(slugs)), slugs, rotation=70, ha="right", fontsize=7)
    ax.set_ylabel("GSR %")
    ax.set_title(f"grasp success rate per type ({data.friction} friction)")
    if paper and any(g in groups for g in paper):
        ax.legend(fontsize=7)
    return _save(fig, path)


def success_heatmap(data: ReportData, path: Path) -> Path:
    """Successes / attempts per object (rows) and scale (columns)."""
    plt = _plt()
    objects = sorted({o for o, _ in data.by_object_scale})
    scales = sorted({s for _, s in data.by_object_scale})
    rate = np.full((len(objects), len(scales)), np.nan)
    for (o, s), (a, ok) in data.by_object_scale.items():
        rate[objects.index(o), scales.index(s)] = ok / a if a else np.nan
    fig, ax = plt.subplots(figsize=(2 + 0.8 * len(scales), 1 + 0.3 * len(objects)))
    im = ax.imshow(100 * rate, vmin=0, vmax=100, cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(scales)), [f"{s:g}" for s in scales])
    ax.set_yticks(range(len(objects)), objects, fontsize=7)
    ax.set_xlabel("scale (m)")
    ax.set_title("success rate per object and scale (%)")
    fig.colorbar(im, ax=ax)
    return _save(fig, path)


def contact_distributions(data: ReportData, path: Path) -> Path:
    """Histograms of the successes' contact counts (CLN) and penetration depths (PD, mm)."""
    plt = _plt()
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3))
    a.hist(data.cln, bins=np.arange(0, max(data.cln, default=1) + 2) - 0.5, color="#4f81bd")
    a.set_xlabel("contacts (CLN)")
    a.set_ylabel("successes")
    b.hist(data.pd_mm, bins=20, color="#c0504d")
    b.set_xlabel("penetration depth PD (mm)")
    return _save(fig, path)


def throughput(data: ReportData, path: Path) -> Path:
    """Attempts and successes over the build's wall time (at the end of each unit)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3))
    t = [0.0] + [p[0] for p in data.timeline]
    ax.step(t, [0] + [p[1] for p in data.timeline], where="post", label="attempts")
    ax.step(t, [0] + [p[2] for p in data.timeline], where="post", label="successes")
    ax.set_xlabel("seconds since the first unit started")
    ax.set_ylabel("cumulative")
    ax.legend(fontsize=8)
    return _save(fig, path)


def _type(tax: Any, slug: str) -> Any:
    return next((t for t in tax.entries if t.slug == slug), None)


def _number(tax: Any, slug: str) -> int:
    return int(getattr(_type(tax, slug), "number", None) or 0)


def _group(tax: Any, slug: str) -> str | None:
    return getattr(_type(tax, slug), "group", None)
