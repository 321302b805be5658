"""``dexonomy grasp-at``: validated grasps of one type with a contact at a given object point."""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    """Attach ``grasp-at`` to the root app."""
    app.command("grasp-at")(grasp_at_command)


def _point(text: str) -> tuple[float, float, float]:
    from dexonomy_core.errors import ConfigError

    try:
        x, y, z = (float(v) for v in text.split(","))
    except ValueError:
        raise ConfigError(
            f"--point {text!r} is not x,y,z", "give three numbers: --point 0.1,0.9,0.0"
        ) from None
    return x, y, z


def grasp_at_command(
    hand: str = typer.Option(..., "--hand", help="Registered hand name or hand.yaml path."),
    obj: Path = typer.Option(..., "--object", help="A prepared object folder (PREPARED_DIR/ID)."),
    point: str = typer.Option(
        ..., "--point", help="x,y,z on the object, in the frame of its mesh/simplified.obj (normalised)."
    ),
    grasp_type: str = typer.Option(..., "--type", help="Grasp type (`dexonomy taxonomy`)."),
    scale: float = typer.Option(0.1, "--scale", min=1e-4, help="Object scale, metres (half its diagonal)."),
    radius: float = typer.Option(
        0.01, "--radius", min=1e-4, help="Metres around the point contacts are drawn from."
    ),
    budget_s: float = typer.Option(5.0, "--budget-s", min=0.0, help="Seconds to keep trying."),
    count: int = typer.Option(1, "--count", min=1, help="Validated grasps wanted."),
    device: str = typer.Option("cpu", "--device", help="Warp device of the alignment."),
    seed: int = typer.Option(0, "--seed"),
    out: Path = typer.Option(..., "--out", help="New folder: the attempts as a dataset (synth's schema)."),
) -> None:
    """Synthesise grasps of a type with a contact at a clicked object point (targeted synthesis)."""
    from dexonomy_core.grasp_at import GraspAtSession, write_result

    xyz = _point(point)
    with GraspAtSession(hand, obj.parent, device=device) as session:
        found = session.grasp_at(
            obj.name, xyz, grasp_type, scale=scale, radius_m=radius, budget_s=budget_s, count=count, seed=seed
        )
    write_result(
        out,
        found,
        hand=hand,
        object_id=obj.name,
        point=xyz,
        grasp_type=grasp_type,
        scale=scale,
        objects_dir=obj.parent,
    )
    first = f"{found.seconds_to_first:.2f} s" if found.seconds_to_first is not None else "none"
    near = ", ".join(f"{d * 1000:.1f}" for d in found.distances_m) or "-"
    typer.echo(
        f"{len(found.grasps)} validated grasp(s) of {len(found.attempts)} attempts in {found.seconds:.1f} s"
        f" (first: {first}); nearest contact to the point, mm: {near}; wrote {out}"
    )
