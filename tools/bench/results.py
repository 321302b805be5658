"""Write docs/results.md and the README's short results table from docs/bench/*.json.

    python tools/bench/results.py            # rewrite both
    python tools/bench/results.py --check    # exit 1 if either is stale (the tests run this)

Nothing here is typed by hand: every number comes from a benchmark's JSON. The README keeps the
block between ``<!-- results:start -->`` and ``<!-- results:end -->``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
BENCH = REPO / "docs" / "bench"
RESULTS = REPO / "docs" / "results.md"
README = REPO / "README.md"
START, END = "<!-- results:start -->", "<!-- results:end -->"

HEADLINE = "fingertip_full_ycb_cpu_d0008_normal.json"
"""The fingertip run under the current validation protocol."""
AGREEMENT = {
    "dexgraspbench_allegro_fingertip_v3.json": "",
    "dexgraspbench_shadow_24_v4.json": "",
    "dexgraspbench_shadow_7_v4.json": "",
}
"""DexGraspBench comparisons the README quotes, and what to say of the run each judged."""
GPU_VALIDATION = "validate_mjwarp_h100_graphs.json"
"""The GPU validator against the CPU validator on the same grasps and machine."""


def _pct(x: Any) -> str:
    return "-" if x is None else f"{100 * float(x):.1f} %"


def _num(x: Any, digits: int = 3) -> str:
    return "-" if x is None else f"{float(x):.{digits}g}"


def _load(name: str) -> dict[str, Any]:
    return json.loads((BENCH / name).read_text())


def _when(d: dict[str, Any]) -> str:
    m = d.get("machine") or {}
    return f"{m.get('when', '?')[:10]}, {m.get('cpus', '?')} CPUs"


def short_table() -> str:
    """The README's table: the paper's headline experiment and DexGraspBench's verdicts."""
    d = _load(HEADLINE)
    r, paper = d["results"]["normal"], d["paper"]
    rows = [
        "| result | ours | reference | source |",
        "| --- | --- | --- | --- |",
        f"| Allegro fingertip, 18 YCB objects x 6 scales: GSR / OSR | {_pct(r['gsr'])} / {_pct(r['osr'])} "
        f"| paper {_pct(paper['gsr'])} / {_pct(paper['osr'])} | `{HEADLINE}` |",
        f"| same run: CLN / CDC median mm / PD / SPD | {_num(r['cln_mean'])} / {_num(r['cdc_median_mm'])} / "
        f"{_num(r['pd_max_mm'])} / {_num(r['spd_max_mm'])} | paper {_num(paper['cln_mean'])} / "
        f"{_num(paper['cdc_median_mm'])} / {_num(paper['pd_max_mm'])} / {_num(paper['spd_max_mm'])} | `{HEADLINE}` |",
    ]
    for name, run_note in AGREEMENT.items():
        a = _load(name)
        default = a["results"]["default_vs_dexgraspbench"]
        preset = a["results"]["dexgraspbench_protocol_vs_dexgraspbench"]
        rows.append(
            f"| verdicts = DexGraspBench's, {a['hand']} {', '.join(a['types'])} ({a['judged_by_both']} grasps{run_note}): "
            f"`--protocol dexgraspbench` / run's own / our successes it accepts | {_pct(preset['agreement'])} / "
            f"{_pct(default['agreement'])} / {_pct(default['our_successes_accepted'])} | DexGraspBench "
            f"{a['dexgraspbench_commit']} itself | `{name}` |"
        )
    g = _load(GPU_VALIDATION)
    normal, hard = (g["results"][f] for f in ("normal", "hard"))
    w_n, w_h = normal["mjwarp"][0], hard["mjwarp"][0]
    rows.append(
        f"| validation on one GPU (`--validator mjwarp`, {w_n['grasps']} grasps), normal / hard: grasps/s, "
        f"agreement with the CPU validator | {_num(w_n['grasps_per_s'])} / {_num(w_h['grasps_per_s'])}, "
        f"{_pct(w_n['agreement'])} / {_pct(w_h['agreement'])} | CPU validator, {normal['cpu']['jobs']} cores of "
        f"the machine: {_num(normal['cpu']['grasps_per_s'])} / {_num(hard['cpu']['grasps_per_s'])} | `{GPU_VALIDATION}` |"
    )
    return "\n".join(rows)


def _rows_of(name: str, d: dict[str, Any]) -> list[str]:
    bench = d.get("bench") or "?"
    proto = str(d.get("protocol") or "")
    results = d.get("results")
    versions = ""
    out = []
    if bench == "dexgraspbench" and isinstance(results, dict):
        for key in ("dexgraspbench_protocol_vs_dexgraspbench", "default_vs_dexgraspbench"):
            t = results[key]
            out.append(
                f"| `{name}` | {d['hand']} {', '.join(d['types'])}: {key.replace('_', ' ')} | {t['n']} grasps: "
                f"agreement {_pct(t['agreement'])}, our successes accepted {_pct(t['our_successes_accepted'])}, "
                f"our failures rejected {_pct(t['our_failures_rejected'])} | {_when(d)} |"
            )
        alt = results.get("dexgraspbench_alt") or {}
        for key, t in alt.items():
            if isinstance(t, dict):
                out.append(
                    f"| `{name}` | {d['hand']} {', '.join(d['types'])}: {key.replace('_', ' ')} ({alt['label']}) | "
                    f"{t['n']} grasps: agreement {_pct(t['agreement'])}, first one's successes accepted "
                    f"{_pct(t['our_successes_accepted'])} | {_when(d)} |"
                )
        return out
    if bench in ("fingertip", "taxonomy") and isinstance(results, dict):
        for friction, r in results.items():
            if not isinstance(r, dict):
                continue
            if bench == "fingertip":
                versions = (r.get("versions") or {}).get("mujoco", "")
                what = f"GSR {_pct(r.get('gsr'))}, OSR {_pct(r.get('osr'))}, CLN {_num(r.get('cln_mean'))}"
            else:
                groups = (d.get("groups") or {}).get(friction) or {}
                what = (
                    ", ".join(f"{g} {_pct(v.get('gsr'))}" for g, v in groups.items())
                    or "per type in the JSON"
                )
            out.append(
                f"| `{name}` | {bench}, {friction}{', MuJoCo ' + versions if versions else ''}: "
                f"{proto[:140]} | {what} | {_when(d)} |"
            )
        return out
    if bench == "validate_mjwarp" and isinstance(results, dict):
        for friction, r in results.items():
            cpu = r.get("cpu") or {}
            for v in r.get("mjwarp") or []:
                t, st = v.get("table") or {}, v.get("settings") or {}
                dev = (v.get("gpu_memory") or {}).get("name") or d.get("device", "?")
                solver = (
                    f"impratio {st.get('impratio')}, {st.get('cone')} cones, {st.get('iterations')}/"
                    f"{st.get('ls_iterations')} iterations, tolerance {st.get('tolerance')}, dt {st.get('timestep')}"
                )
                if v.get("timings"):
                    solver += (
                        f"; batches of up to {max(v.get('batch_worlds') or [0])} worlds,"
                        f" {v['timings'].get('compactions')} compactions"
                    )
                out.append(
                    f"| `{name}` | validate:mjwarp ({dev}) vs validate:mujoco ({cpu.get('jobs')} processes), {friction}, "
                    f"{solver} | {v['grasps']} grasps: agreement {_pct(v.get('agreement'))} (CPU only "
                    f"{t.get('cpu_only')}, Warp only {t.get('warp_only')}); {_num(v['grasps_per_s'])} vs "
                    f"{_num(cpu.get('grasps_per_s'))} grasps/s | {_when(d)} |"
                )
        return out
    if bench == "faults_fuzz":
        s = d["summary"]
        what = (
            f"{s['cases']} meshes: {s['prepared']} prepared, {s['refused']} refused; internal errors "
            f"{s['internal_errors']}, tracebacks {s['tracebacks']}, crashed {s['crashed_workers']}"
        )
        return [
            f"| `{name}` | mesh fuzzing through objects prepare ({s['params']} parameters) | {what} | {_when(d)} |"
        ]
    if bench == "faults_kill":
        what = "; ".join(
            f"{c['command']}: {c['kills']} kills, {c['equal']}/{c['finished_runs_compared']} equal"
            for c in d["chains"]
        )
        return [f"| `{name}` | kill -9 at random moments, then the same command | {what} | {_when(d)} |"]
    if bench == "faults_diskfull":
        what = "; ".join(
            f"{c['command']}: exit {c['exit_full']}, then {'equal' if c['resumed_equal'] else 'DIFFERENT'}"
            for c in d["cases"]
        )
        return [f"| `{name}` | a full disk under --out, then space | {what} | {_when(d)} |"]
    if bench == "grasp_at":
        order = (
            "template contacts nearest the click first" if d.get("nearest_first", True) else "aligner's order"
        )
        return [
            f"| `{name}` | grasp-at {r['hand']} {r['type']}: {r['clicks']} random clicks on the objects at scales "
            f"{', '.join(f'{x:g}' for x in d['scales'])} m, budget {d['budget_s']:g} s, radius "
            f"{1000 * d['radius_m']:g} mm, {order} | validated grasp found for {_pct(r['found_share'])}; first "
            f"after {_num(r['first_median_s'])} s median, {_num(r['first_p90_s'])} s p90; nearest contact "
            f"{_num(None if r['distance_median_m'] is None else 1000 * r['distance_median_m'])} mm median, within "
            f"1.5 cm for {_pct(r['within_1_5cm_share'])} of clicks | {_when(d)} |"
            for r in d["results"]
        ]
    if bench == "build_real":
        pl = d["plan"]
        groups = ", ".join(f"{g} {_pct(v['gsr'])}" for g, v in d["by_group"].items())
        return [
            f"| `{name}` | dexonomy build: {', '.join(pl['hands'])} {', '.join(pl['types'])} types x "
            f"{pl['objects']} x scales {', '.join(f'{x:g}' for x in pl['scales'])} x {pl['attempts']} attempts, "
            f"{pl['jobs']} jobs | {d['units_finished']} of {d['units_planned']} units in {_num(d['seconds'] / 60)} min; "
            f"{d['successes']} of {d['attempts']} attempts validated (GSR {_pct(d['gsr'])}: {groups}), "
            f"{d['types_with_a_success']} of {d['types']} types with a success, OSR {_pct(d['osr'])} | {_when(d)} |"
        ]
    if bench == "build":
        rows = [
            f"| `{name}` | build scaling, {r['executor']} ({r['units']} units) | "
            f"{_num(r.get('units_per_s'))} units/s, {_num(r.get('attempts_per_s'))} attempts/s, "
            f"x{_num(r.get('speedup_vs_jobs1'))} of --jobs 1, same grasps: {r.get('same_grasps_as_jobs1')} | {_when(d)} |"
            for r in d.get("scaling") or []
        ]
        rows += [
            f"| `{name}` | build bookkeeping, {r['executor']}: {r['units']} no-op units | {_num(r['ms_per_unit'])} ms "
            f"per unit, driver peak {_num(r['driver_peak_rss_mb'])} MB | {_when(d)} |"
            for r in d.get("overhead") or []
        ]
        return rows
    return [f"| `{name}` | {bench}: {proto[:140]} | see the JSON | {_when(d)} |"]


def results_page() -> str:
    lines = [
        "# Results",
        "",
        "Generated by `python tools/bench/results.py` from `docs/bench/*.json`; do not edit. Runs",
        "before `docs/decisions/0001-validation-physics.md` and `0008-validation-motion-and-shadow-coupling.md`",
        "used earlier validation protocols. Each JSON holds the full protocol, versions and per-object numbers.",
        "",
        "## Headline",
        "",
        short_table(),
        "",
        "## Every benchmark",
        "",
        "| file | what | result | when |",
        "| --- | --- | --- | --- |",
    ]
    for path in sorted(BENCH.glob("*.json")):
        lines += [row.replace("\n", " ") for row in _rows_of(path.name, json.loads(path.read_text()))]
    return "\n".join(lines) + "\n"


def readme_with_table(text: str) -> str:
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{START}\n{short_table()}\n{END}{tail}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="exit 1 if docs/results.md or the README is stale")
    args = ap.parse_args()
    page, readme = results_page(), readme_with_table(README.read_text())
    if args.check:
        stale = [p.name for p, text in ((RESULTS, page), (README, readme)) if p.read_text() != text]
        if stale:
            print(f"stale: {', '.join(stale)} — run python tools/bench/results.py", file=sys.stderr)
            sys.exit(1)
        return
    RESULTS.write_text(page)
    README.write_text(readme)
    print(f"wrote {RESULTS.relative_to(REPO)} and the README's results table")


if __name__ == "__main__":
    main()
