"""``dexonomy objects``: prepare meshes into simulation-ready object folders, list and show them.

Only typer and the light core are imported here; the pipeline (trimesh, warp, coacd) is imported
inside the commands.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import typer

objects_app = typer.Typer(
    help="Prepare object meshes (repair, query surface, convex pieces) and inspect them.",
    no_args_is_help=True,
)


@objects_app.command("prepare")
def prepare(
    inputs: list[Path] = typer.Argument(
        ..., help="Mesh files (obj, stl, ply, off, glb, gltf) or folders searched recursively."
    ),
    out: Path = typer.Option(..., "--out", "-o", help="OBJECTS_DIR: one folder per object is written here."),
    jobs: int = typer.Option(0, "--jobs", "-j", help="Worker processes (0: one per core)."),
    force: bool = typer.Option(False, "--force", help="Redo objects the cache says are finished."),
    seed: int = typer.Option(0, "--seed", help="Seed of every random choice (sampling, CoACD)."),
    target_vertices: int = typer.Option(2000, "--target-vertices", help="Query-surface vertex target."),
    coacd_threshold: float = typer.Option(0.05, "--coacd-threshold", help="CoACD concavity threshold."),
    max_pieces: int = typer.Option(32, "--max-pieces", help="Most convex pieces per object (-1: no limit)."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
    accept_repairs: bool = typer.Option(
        False,
        "--accept-repairs",
        help="Keep objects whose repairs change the shape (volume by over 10 %, holes capped, NaN vertices "
        "dropped, thin walls thickened) instead of failing them.",
    ),
) -> None:
    """Prepare every INPUT into OBJECTS_DIR/<id>/; exit status 1 if any object failed."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from dexonomy_core.objects.batch import prepare_batch
    from dexonomy_core.objects.prepare import PrepareParams

    params = PrepareParams(
        seed=seed,
        target_vertices=target_vertices,
        coacd_threshold=coacd_threshold,
        coacd_max_hulls=max_pieces,
    )
    console = Console(stderr=True)
    progress = Progress(
        TextColumn("[bold]objects"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TextColumn("{task.description}"),
        console=console, disable=quiet or not console.is_terminal,
    )  # fmt: skip
    with progress:
        task = progress.add_task("", total=None)

        def on_start(total: int) -> None:
            progress.update(task, total=total)

        def on_record(record: dict) -> None:
            progress.update(
                task,
                advance=1,
                description=f"{record.get('id') or Path(record['source']).name}: {record['status']}",
            )
            if record["status"] == "failed":
                progress.console.print(f"[red]failed[/red] {record['reason']}")
            elif record.get("repairs"):
                kinds = ", ".join(dict.fromkeys(record["repairs"]))
                progress.console.print(
                    f"repaired {record.get('id')}: {kinds} (details: dexonomy objects show {out} {record.get('id')})",
                    soft_wrap=True,
                    highlight=False,
                )

        result = prepare_batch(
            inputs,
            out,
            params=params,
            jobs=jobs or os.cpu_count(),
            force=force,
            on_start=on_start,
            on_record=on_record,
            accept_repairs=accept_repairs,
        )
    n_ok, n_cached, n_failed = len(result.ok), len(result.cached), len(result.failed)
    typer.echo(f"{n_ok} prepared, {n_cached} already up to date, {n_failed} failed -> {out}")
    if n_failed:
        typer.echo(f"failures: {out / 'failures.jsonl'}", err=True)
        raise typer.Exit(1)


@objects_app.command("list")
def list_objects(
    objects_dir: Path = typer.Argument(..., help="OBJECTS_DIR written by `dexonomy objects prepare`."),
    as_json: bool = typer.Option(False, "--json", help="One JSON object per line instead of a table."),
) -> None:
    """A table of the objects: id, status, faces, pieces, volume, reason if failed."""
    from dexonomy_core.errors import ObjectError
    from dexonomy_core.objects.folder import list_prepared_objects, read_failures

    if not objects_dir.is_dir():
        raise ObjectError(
            f"{objects_dir}: no such objects folder", "run `dexonomy objects prepare ... --out` first"
        )
    rows = []
    for obj in list_prepared_objects(objects_dir):
        rows.append(
            {
                "id": obj.id,
                "status": "ok",
                "faces": obj.info["query_surface"]["faces"],
                "pieces": obj.info["decomposition"]["pieces"],
                "volume": round(obj.volume, 5),
                "reason": "",
            }
        )
    for failure in read_failures(objects_dir):
        rows.append(
            {
                "id": failure.get("id") or Path(failure["source"]).name,
                "status": "failed",
                "faces": "",
                "pieces": "",
                "volume": "",
                "reason": failure["reason"],
            }
        )
    if not rows:
        from dexonomy_core.objects.folder import prepare_hint

        raise ObjectError(f"{objects_dir} holds no prepared object", prepare_hint(objects_dir))
    if as_json:
        for row in rows:
            typer.echo(json.dumps(row))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(
        "id", "status", "faces", "pieces", "volume (normalised units³)", "reason", title=str(objects_dir)
    )
    for row in rows:
        table.add_row(*(str(row[k]) for k in ("id", "status", "faces", "pieces", "volume", "reason")))
    Console(width=200).print(table)


@objects_app.command("show")
def show(
    objects_dir: Path = typer.Argument(..., help="OBJECTS_DIR."),
    object_id: str = typer.Argument(..., help="The object's id (its folder name)."),
) -> None:
    """Everything recorded about one object (info/prepared.json, summarised)."""
    from dexonomy_core.errors import UnknownNameError
    from dexonomy_core.objects.folder import list_prepared_objects, load_prepared_object, read_failures

    path = objects_dir / object_id
    if not path.is_dir():
        failed = [f for f in read_failures(objects_dir) if f.get("id") == object_id]
        if failed:
            typer.echo(
                f"{object_id}: failed\n  source: {failed[-1]['source']}\n  reason: {failed[-1]['reason']}"
            )
            raise typer.Exit(1)
        raise UnknownNameError("object", object_id, [o.id for o in list_prepared_objects(objects_dir)])
    obj = load_prepared_object(path)
    info = obj.info
    qs, mp, qual = info["query_surface"], info["mass_properties"], info["quality"]
    lines = [
        f"{obj.id}  ({obj.path})",
        f"  source      {info['source']['path']}",
        f"              sha256 {info['source']['sha256'][:16]}…  {info['source']['faces']} faces, {info['source']['shells']} shells",
        f"  normalised  centre {[round(x, 6) for x in info['normalisation']['center']]}, scale {info['normalisation']['scale']:.6g} "
        f"(source diagonal {info['normalisation']['source_diagonal']:.4g}, units {info['normalisation']['units_guess']})",
        f"  surface     {qs['vertices']} vertices, {qs['faces']} faces, genus {qs['genus']}, grid step {qs['grid_h']:.4g}, "
        f"watertight {qs['watertight']}",
        f"  fidelity    distance to source median {qual['dist_median']:.5f}, p95 {qual['dist_p95']:.5f}; "
        f"volume / source volume {qual['volume_ratio']:.4f}",
        f"  pieces      {info['decomposition']['pieces']} convex pieces (coacd)",
        f"  mass        volume {mp['volume']:.6g} (density 1, scale 1), centre of mass {[round(x, 5) for x in mp['center_of_mass']]}",
        f"  time        {info['seconds']:.1f} s, peak memory {info['peak_rss_mb']:.0f} MB",
        "  repairs",
    ]
    lines += [f"    - {r['kind']}: {r['detail']}" for r in info["repairs"]] or ["    (none)"]
    typer.echo("\n".join(lines))


def register(app: typer.Typer) -> None:
    """Attach the ``objects`` commands to the root app."""
    app.add_typer(objects_app, name="objects")
