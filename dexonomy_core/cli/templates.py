"""``dexonomy templates``: list, show, check and author grasp templates.

Templates are data files ``taxonomy/templates/<hand>/<slug>[_<variant>].yaml`` (and in any
template folder a plugin registers); see :mod:`dexonomy_core.templates` for the layout.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Optional

import typer

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import GraspTemplate

templates_app = typer.Typer(help="List, show, check and author grasp templates.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    """Attach the ``templates`` commands to the root app."""
    app.add_typer(templates_app, name="templates")


def _hands(hand: str | None) -> list[str]:
    from dexonomy_core.plugins import registries

    return [hand] if hand else registries().hands.names()


def _chosen_templates(name: str | None, hand: str | None) -> list[tuple[LoadedHand, list[GraspTemplate]]]:
    """(hand, templates) pairs for a template name, a grasp-type id, or the path of a template
    file (its hand from the file); every template of every hand (or of ``hand``) when ``name``
    is None."""
    from dexonomy_core.errors import ConfigError
    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import TemplateLibrary, load_template, read_template_file, template_file_path

    path = template_file_path(name) if name else None
    if name and path is None and Path(name).suffix in (".yaml", ".yml"):
        raise ConfigError(f"no template file {name}", "check the path, or give a template name or type id")
    if path is not None:
        file_hand = read_template_file(path).hand
        if hand and hand != file_hand:
            raise ConfigError(
                f"{path} is a template of {file_hand}, not {hand}", f"drop --hand or pass --hand {file_hand}"
            )
        template = load_template(path)  # every error names the file, an unknown hand too
        return [(load_hand(file_hand), [template])]
    out = []
    for hand_name in _hands(hand):
        loaded = load_hand(hand_name)
        library = TemplateLibrary(loaded)
        out.append((loaded, library.resolve(name) if name else list(library)))
    return out


@templates_app.command("list")
def list_command(hand: Optional[str] = typer.Option(None, "--hand", help="Only this hand.")) -> None:  # noqa: UP045
    """Every template: hand, name, type, contacts, required groups, n_evo, file.

    Read from the template files and the hand descriptions alone: listing needs no hand model
    (``templates check`` loads the model and checks each template against it)."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.hand.loader import read_description, resolve_hand_path
    from dexonomy_core.records import required_groups_from_contacts
    from dexonomy_core.taxonomy import resolve_grasp_type
    from dexonomy_core.templates import read_template_file
    from dexonomy_core.templates.library import template_files

    table = Table(title="dexonomy templates")
    for col in ("hand", "name", "type", "contacts", "groups", "n_evo", "file"):
        table.add_column(col, overflow="fold")
    for name in _hands(hand):
        desc = read_description(resolve_hand_path(name))
        fingers = {f.name: list(f.links) for f in desc.fingers}
        for path in template_files(name):
            tf = read_template_file(path)
            groups = required_groups_from_contacts(tf.contacts, fingers, list(desc.palm_links))  # type: ignore[arg-type]
            table.add_row(
                name,
                path.stem,
                resolve_grasp_type(tf.type).slug,
                str(len(tf.contacts)),
                ", ".join(g.name for g in groups),
                str(tf.n_evo),
                str(path),
            )
    Console().print(table)


@templates_app.command("show")
def show_command(
    name: str = typer.Argument(..., help="Template name (file stem), a grasp-type id, or a template file."),
    hand: Optional[str] = typer.Option(None, "--hand", help="The hand (a template file names its own)."),  # noqa: UP045
) -> None:
    """Joints (degrees) and contacts (link frame) of one template, and its contacts in the root frame."""
    import numpy as np
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.errors import ConfigError
    from dexonomy_core.templates import template_file_path, template_geometry

    if hand is None and template_file_path(name) is None:
        raise ConfigError(f"no --hand for {name!r}", "give --hand, or the path of a template file")
    console = Console()
    for loaded, templates in _chosen_templates(name, hand):
        for t in templates:
            geo = template_geometry(loaded, t)
            console.print(
                f"[bold]{t.name}[/bold]  hand {t.hand}  type {t.grasp_type}  n_evo {t.n_evo}  ({t.source})"
            )
            console.print(
                "joints (deg): " + ", ".join(f"{k} {np.degrees(v):.1f}" for k, v in t.joints.items())
            )
            table = Table()
            for col in (
                "#",
                "link",
                "point (link, mm)",
                "normal (link)",
                "point (root, mm)",
                "normal (root)",
            ):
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
    name: Optional[str] = typer.Argument(  # noqa: UP045
        None, help="Template name, type id or template file; all templates when omitted."
    ),
    hand: Optional[str] = typer.Option(None, "--hand", help="Only this hand."),  # noqa: UP045
) -> None:
    """Check templates: contacts within 2 mm of their links, normals outward, joint limits, no
    self-collision, required groups, agreement with the taxonomy. Exit 1 if any check fails."""
    from rich.console import Console
    from rich.table import Table

    from dexonomy_core.templates import check_template

    console = Console()
    failed = 0
    for loaded, chosen in _chosen_templates(name, hand):
        hand_name = loaded.name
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


_CONTACTS_HELP = (
    "Comma-separated contacts: LINK (on its pad, facing --towards), LINK:KEYPOINT, "
    "LINK@x,y,z (explicit point, link frame, metres; normal from the link's surface) or LINK@x,y,z/nx,ny,nz."
)
_IK_HELP = (
    "Shape the grasp with inverse kinematics (mink) from the given joints: 'NAME=x,y,z;...', NAME a "
    "keypoint (or a link: its origin), the target in the root frame, metres."
)
_TOWARDS_HELP = "x,y,z (root frame, m): the point the pads face; default the hand's grasp centre."


def _shape_joints(loaded: LoadedHand, joints: dict[str, float], ik: str | None) -> dict[str, float]:
    from dexonomy_core.templates.authoring import parse_ik_targets, solve_ik

    if ik is None:
        return joints
    solved, residual = solve_ik(loaded, joints, parse_ik_targets(ik))
    typer.echo("IK: " + ", ".join(f"{k} within {v * 1e3:.2f} mm" for k, v in residual.items()))
    return {**joints, **solved}


def _check_and_write(loaded: LoadedHand, template: GraspTemplate, out: Path, notes: str = "") -> None:
    from dexonomy_core.templates import check_template, template_to_yaml

    results = check_template(loaded, template)
    for r in results:
        typer.echo(f"{'ok  ' if r.ok else 'FAIL'} {r.check} {r.subject}: {r.detail}")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(template_to_yaml(template, notes=notes))
    tmp.replace(out)
    typer.echo(f"wrote {out}")
    if any(not r.ok for r in results):
        raise typer.Exit(1)


def _check_file_name(out: Path, grasp_type: str) -> None:
    """A template file is named ``<slug>[_<variant>].yaml`` after its type: say so before any work."""
    from dexonomy_core.errors import ConfigError, UnknownNameError
    from dexonomy_core.taxonomy import default_taxonomy, resolve_grasp_type

    slug = resolve_grasp_type(grasp_type).slug
    try:
        named = default_taxonomy().split_template_stem(out.stem)[0].slug if out.suffix == ".yaml" else None
    except UnknownNameError:
        named = None
    if named != slug:
        raise ConfigError(
            f"--out {out.name}: a {slug} template file is named {slug}.yaml or {slug}_<variant>.yaml",
            f"e.g. --out {out.with_name(slug + '_mine.yaml')}",
        )


@templates_app.command("new")
def new_command(
    hand: str = typer.Option(..., "--hand", help="The hand."),
    grasp_type: str = typer.Option(..., "--type", help="Grasp-type id (number, slug, name, fingertip)."),
    qpos: str = typer.Option(
        ..., "--qpos", help="A YAML/JSON file of joint angles by name, or 'name=value,...'."
    ),
    contacts: str = typer.Option(..., "--contacts", help=_CONTACTS_HELP),
    out: Path = typer.Option(..., "--out", help="The template file to write (<slug>[_<variant>].yaml)."),
    degrees: bool = typer.Option(False, "--degrees", help="--qpos values are in degrees."),
    ik: Optional[str] = typer.Option(None, "--ik", help=_IK_HELP),  # noqa: UP045
    towards: Optional[str] = typer.Option(None, "--towards", help=_TOWARDS_HELP),  # noqa: UP045
    notes: str = typer.Option("", "--notes", help="A line on how the template was made."),
    force: bool = typer.Option(False, "--force", help="Overwrite an existing file."),
) -> None:
    """Author a template: joints by name (optionally shaped by IK), contacts on pads facing the
    grasp centre, on keypoints or at explicit points; checked, and written out with explicit
    points and normals."""
    from dexonomy_core.errors import ConfigError
    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates.authoring import (
        build_template,
        full_joints,
        make_contacts,
        parse_contacts,
        parse_joint_values,
        parse_point,
    )

    loaded = load_hand(hand)
    if out.exists() and not force:
        raise ConfigError(f"{out} exists", "pass --force to overwrite it, or change it with `templates edit`")
    _check_file_name(out, grasp_type)
    specs = parse_contacts(contacts)
    joints = _shape_joints(loaded, full_joints(loaded, parse_joint_values(qpos, loaded, degrees)), ik)
    made = make_contacts(
        loaded, joints, specs, None if towards is None else parse_point(towards, "--towards")
    )
    _check_and_write(loaded, build_template(loaded, grasp_type, out.stem, joints, made), out, notes)


@templates_app.command("edit")
def edit_command(
    template_file: Path = typer.Argument(..., help="The template file (written back in place unless --out)."),
    qpos: Optional[str] = typer.Option(  # noqa: UP045
        None, "--qpos", help="Joint angles to change (a file, or 'name=value,...'); the others stay."
    ),
    degrees: bool = typer.Option(False, "--degrees", help="--qpos values are in degrees."),
    ik: Optional[str] = typer.Option(None, "--ik", help=_IK_HELP),  # noqa: UP045
    contacts: Optional[str] = typer.Option(  # noqa: UP045
        None, "--contacts", help="Replace every contact. " + _CONTACTS_HELP
    ),
    add_contacts: Optional[str] = typer.Option(  # noqa: UP045
        None, "--add-contacts", help="Contacts to add (same forms as --contacts)."
    ),
    drop_contacts: Optional[str] = typer.Option(  # noqa: UP045
        None, "--drop-contacts", help="Comma-separated links whose contacts are removed."
    ),
    towards: Optional[str] = typer.Option(  # noqa: UP045
        None, "--towards", help=_TOWARDS_HELP.replace("default", "default the file's object_centre, else")
    ),
    notes: Optional[str] = typer.Option(None, "--notes", help="Replace the notes."),  # noqa: UP045
    out: Optional[Path] = typer.Option(None, "--out", help="Write here instead of in place."),  # noqa: UP045
) -> None:
    """Change a template: joints, IK shaping, contacts replaced, added or dropped; the result is
    checked and written back (contacts kept stay fixed on their links)."""
    import numpy as np

    from dexonomy_core.errors import ConfigError, UnknownNameError
    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import load_template, read_template_file
    from dexonomy_core.templates.authoring import (
        build_template,
        make_contacts,
        parse_contacts,
        parse_joint_values,
        parse_point,
    )

    if not template_file.is_file():
        raise ConfigError(f"{template_file} is not a file", "give the path of a template .yaml")
    if contacts is not None and add_contacts is not None:
        raise ConfigError("--contacts and --add-contacts together", "replace all (--contacts) or add some")
    original = load_template(template_file)
    if out is not None:
        _check_file_name(out, original.grasp_type)
    loaded = load_hand(original.hand)
    joints = dict(original.joints)
    if qpos is not None:
        joints.update(parse_joint_values(qpos, loaded, degrees))
    joints = _shape_joints(loaded, joints, ik)
    spec = read_template_file(template_file)
    centre: np.ndarray | None
    if towards is not None:
        centre = parse_point(towards, "--towards")
    else:  # new pad contacts face the file's virtual object, as its own pad contacts do
        centre = None if spec.object_centre is None else np.asarray(spec.object_centre, float)
    kept = [] if contacts is not None else list(original.contacts)
    if drop_contacts is not None:
        dropped = {s.strip() for s in drop_contacts.split(",") if s.strip()}
        have = {c.link for c in kept}
        for link in sorted(dropped - have):
            raise UnknownNameError("contact link", link, sorted(have))
        kept = [c for c in kept if c.link not in dropped]
    new_specs = contacts if contacts is not None else add_contacts
    if new_specs is not None:
        kept += make_contacts(loaded, joints, parse_contacts(new_specs), centre)
    if not kept:
        raise ConfigError("the edit leaves the template without contacts", "keep or add at least one")
    template = build_template(
        loaded, original.grasp_type, original.name, joints, kept, n_evo=original.n_evo, parent=original.parent
    )
    text_notes = spec.notes if notes is None else notes
    _check_and_write(loaded, template, out or template_file, text_notes)
