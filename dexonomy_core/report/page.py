"""The report page: a static HTML file beside its figures."""

from __future__ import annotations

import html
from pathlib import Path
from typing import Any

from dexonomy_core.report.collect import ReportData


def write_page(
    out: Path, title: str, summary: dict[str, Any], data: ReportData, figures: dict[str, Path]
) -> Path:
    """``out/index.html``: the summary table and every figure (relative links)."""
    rows = [
        ("hands", ", ".join(data.hands)),
        ("friction", data.friction),
        ("attempts", summary.get("attempts")),
        ("successes", summary.get("successes")),
        ("GSR", _pct(summary.get("gsr"))),
        ("OSR", _pct(summary.get("osr"))),
        ("CLN mean", _num(summary.get("cln_mean"))),
        ("CDC median (mm)", _num(summary.get("cdc_median_mm"))),
        ("PD max (mm)", _num(summary.get("pd_max_mm"))),
    ]
    table = "\n".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(str(v))}</td></tr>" for k, v in rows)
    body = "\n".join(
        f'<figure><img src="{html.escape(p.relative_to(out).as_posix())}" alt="{html.escape(name)}"><figcaption>{html.escape(name)}</figcaption></figure>'
        for name, p in figures.items()
    )
    page = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:1100px}}table{{border-collapse:collapse}}
th,td{{border:1px solid #ccc;padding:4px 10px;text-align:left}}img{{max-width:100%}}
figure{{margin:2em 0}}</style></head>
<body><h1>{html.escape(title)}</h1>
<table>{table}</table>
{body}
</body></html>
"""
    path = out / "index.html"
    path.write_text(page)
    return path


def _pct(v: Any) -> str:
    return "-" if v is None else f"{100 * v:.1f} %"


def _num(v: Any) -> str:
    return "-" if v is None else f"{v:.3g}"
