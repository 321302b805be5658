"""``dexonomy templates``: list, show, check and author grasp templates.

Templates are data files ``taxonomy/templates/<hand>/<slug>[_<variant>].yaml`` (and in any
template folder a plugin registers); see :mod:`dexonomy_core.templates` for the layout.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

templates_app = typer.Typer(help="List, show, check and author grasp templates.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    """Attach the ``templates`` commands to the root app."""
    app.add_typer(templates_app, name="templates")


def _hands(hand: str | None) -> list[str]:
    from dexonomy_core.plugins import registries

    return [hand] if hand else registries().hands.names()


@templates_app.command("list")
def list_command(hand: Optional[str] = typer.Option(None, "--hand", help="Only this hand.")) -> None:  # noqa: UP045
    """Every template: hand, name, type, contacts, required groups, n_evo, file."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import TemplateLibrary

    table = Table(title="dexonomy templates")
    for col in ("hand", "name", "type", "contacts", "groups", "n_evo", "file"):
        table.add_column(col, overflow="fold")
    for name in _hands(hand):
        library = TemplateLibrary(load_hand(name))
        for t in library:
            table.add_row(
                name,
                t.name,
                t.grasp_type,
                str(len(t.contacts)),
                ", ".join(g.name for g in t.required_groups),
                str(t.n_evo),
                t.source,
            )
    Console().print(table)


@templates_app.command("show")
def show_command(
    name: str = typer.Argument(..., help="Template name (file stem) or a grasp-type id."),
    hand: str = typer.Option(..., "--hand", help="The hand."),
) -> None:
    """Joints (degrees) and contacts (link frame) of one template, and its contacts in the root frame."""
    import numpy as np
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import TemplateLibrary, template_geometry

    loaded = load_hand(hand)
    console = Console()
    for t in TemplateLibrary(loaded).resolve(name):
        geo = template_geometry(loaded, t)
        console.print(
            f"[bold]{t.name}[/bold]  hand {t.hand}  type {t.grasp_type}  n_evo {t.n_evo}  ({t.source})"
        )
        console.print("joints (deg): " + ", ".join(f"{k} {np.degrees(v):.1f}" for k, v in t.joints.items()))
        table = Table()
        for col in ("#", "link", "point (link, mm)", "normal (link)", "point (root, mm)", "normal (root)"):
            table.add_column(col)
        for i, c in enumerate(t.contacts):
            table.add_row(
                str(i),
                c.link,
                _vec(np.asarray(c.point) * 1000, 1),
                _vec(c.normal, 3),
                _vec(geo.contact_points[i] * 1000, 1),
                _vec(geo.contact_normals[i], 3),
            )
        console.print(table)


def _vec(v, digits: int) -> str:
    return "[" + ", ".join(f"{float(x):.{digits}f}" for x in v) + "]"


@templates_app.command("check")
def check_command(
    name: Optional[str] = typer.Argument(None, help="Template name or type id; all templates when omitted."),  # noqa: UP045
    hand: Optional[str] = typer.Option(None, "--hand", help="Only this hand."),  # noqa: UP045
) -> None:
    """Check templates: contacts within 2 mm of their links, normals outward, joint limits, no
    self-collision, required groups, agreement with the taxonomy. Exit 1 if any check fails."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import TemplateLibrary, check_template

    console = Console()
    failed = 0
    for hand_name in _hands(hand):
        loaded = load_hand(hand_name)
        library = TemplateLibrary(loaded)
        chosen = library.resolve(name) if name else list(library)
        for t in chosen:
            results = check_template(loaded, t)
            bad = [r for r in results if not r.ok]
            failed += bool(bad)
            table = Table(title=f"{hand_name}/{t.name}: {'FAIL' if bad else 'ok'}")
            for col in ("check", "subject", "result", "detail"):
                table.add_column(col, overflow="fold")
            for r in results:
                table.add_row(r.check, r.subject, "ok" if r.ok else "[red]FAIL[/red]", r.detail)
            console.print(table)
    if failed:
        raise typer.Exit(1)


@templates_app.command("new")
def new_command(
    hand: str = typer.Option(..., "--hand", help="The hand."),
    grasp_type: str = typer.Option(..., "--type", help="Grasp-type id (number, slug, name, fingertip)."),
    qpos: str = typer.Option(
        ..., "--qpos", help="A YAML/JSON file of joint angles by name, or 'name=value,...'."
    ),
    contacts: str = typer.Option(
        ..., "--contacts", help="Comma-separated links (or link:keypoint) that carry contacts."
    ),
    out: Path = typer.Option(..., "--out", help="The template file to write (<slug>[_<variant>].yaml)."),
    degrees: bool = typer.Option(False, "--degrees", help="--qpos values are in degrees."),
    towards: str | None = typer.Option(
        None,
        "--towards",
        help="x,y,z (root frame, m): the point the pads face; default the hand's grasp centre.",
    ),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing file."),
) -> None:
    """Author a template: each named contact is placed on its link's pad facing the grasp
    centre (or a keypoint), checked, and written out with explicit points and normals."""
    import math

    import numpy as np
    import yaml

    from dexonomy_core.errors import ConfigError
    from dexonomy_core.hand import load_hand
    from dexonomy_core.records import Contact, GraspTemplate, required_groups_from_contacts
    from dexonomy_core.taxonomy import resolve_grasp_type
    from dexonomy_core.templates import check_template, place_contact_on_pad, template_to_yaml

    loaded = load_hand(hand)
    gtype = resolve_grasp_type(grasp_type)
    if out.exists() and not force:
        raise ConfigError(f"{out} exists", "pass --force to overwrite it")
    if Path(qpos).is_file():
        raw = yaml.safe_load(Path(qpos).read_text())
    else:
        try:
            raw = {
                k.strip(): float(v) for k, v in (item.split("=") for item in qpos.split(",") if item.strip())
            }
        except ValueError:
            raise ConfigError(
                f"--qpos {qpos!r} is neither a file nor name=value pairs", "e.g. --qpos ffj1=0.5,ffj2=0.4"
            ) from None
    if not isinstance(raw, dict):
        raise ConfigError("--qpos must give joint angles by name", "a mapping joint: angle")
    scale = math.pi / 180 if degrees else 1.0
    unknown = [j for j in raw if j not in loaded.joint_names]
    if unknown:
        raise ConfigError(
            f"--qpos: unknown joint(s) {', '.join(unknown)}", f"valid joints: {', '.join(loaded.joint_names)}"
        )
    model = loaded.model
    joints = {}
    for j in loaded.joint_names:
        jid = model.joint(j).id
        if j in raw:
            joints[j] = float(raw[j]) * scale
        else:  # a joint not given rests at 0, moved into its range
            joints[j] = float(np.clip(0.0, *model.jnt_range[jid])) if model.jnt_limited[jid] else 0.0
    centre = None if towards is None else np.array([float(x) for x in towards.split(",")])
    keypoints = {k.name: k for k in loaded.description.keypoints}
    made = []
    for item in (c.strip() for c in contacts.split(",") if c.strip()):
        link, _, kp = item.partition(":")
        if link not in loaded.body_names:
            from dexonomy_core.errors import UnknownNameError

            raise UnknownNameError("link", link, [b for b in loaded.body_names if b != "world"])
        if kp:
            if kp not in keypoints or keypoints[kp].link != link:
                raise ConfigError(
                    f"--contacts: no keypoint {kp!r} on {link}",
                    "valid: " + ", ".join(k for k, v in keypoints.items() if v.link == link),
                )
            made.append(
                Contact(
                    link=link,
                    point=np.asarray(keypoints[kp].point),
                    normal=np.asarray(keypoints[kp].normal),
                    keypoint=kp,
                )
            )
        else:
            point, normal = place_contact_on_pad(loaded, joints, link, centre)
            made.append(Contact(link=link, point=np.asarray(point), normal=np.asarray(normal)))
    fingers = {f.name: list(f.links) for f in loaded.description.fingers}
    template = GraspTemplate(
        hand=loaded.name,
        grasp_type=gtype.slug,
        name=out.stem,
        joints=joints,
        contacts=tuple(made),
        required_groups=required_groups_from_contacts(made, fingers, list(loaded.description.palm_links)),
    )
    results = check_template(loaded, template)
    for r in results:
        typer.echo(f"{'ok  ' if r.ok else 'FAIL'} {r.check} {r.subject}: {r.detail}")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(template_to_yaml(template))
    typer.echo(f"wrote {out}")
    if any(not r.ok for r in results):
        raise typer.Exit(1)
