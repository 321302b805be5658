"""Onboard a new hand: a complete, checked ``hand.yaml`` from a model, inside a plugin package.

:func:`infer_structure` reads the kinematic tree of an MJCF (palm = the body where the finger
chains branch, fingers = the chains from there to the leaves, named from their bodies' names),
:func:`describe_hand` turns it into a description whose geometry block (palm normal, grasp
centre, keypoints, skeleton) comes from :func:`dexonomy_core.hand.checks.suggest_geometry`, and
:func:`write_hand_package` lays it out as a pip-installable plugin that registers the hand and a
template folder through the same entry point the built-in hands use. ``dexonomy add-hand`` runs
the three and then the hand's checks.
"""

from __future__ import annotations

import re
import textwrap
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dexonomy_core.errors import ConfigError, HandDescriptionError, UnknownNameError
from dexonomy_core.hand.schema import MODEL_FRAME

MIN_ARMATURE = 1e-4
"""kg m²: a hand joint with less rotor inertia than this gets :data:`ONBOARD_ARMATURE` on onboarding."""

ONBOARD_ARMATURE = 2e-4
"""kg m²: the rotor inertia ``add-hand`` gives a model whose joints have none (the Shadow
Menagerie model's value; the reflected inertia of a geared finger motor).

Measured on the Menagerie LEAP hand (armature 0, links of 16–44 g): its fingertip grasps on YCB
objects squeezed and then slid off in validation with no external force — 0 of 51 validated;
the same grasps with armature 2e-4: 47 of 51 (5e-5: 5 of 51; damping 0.1 instead: 0 of 51)."""

FINGER_TOKENS = (
    ("thumb", ("thumb", "th")),
    ("index", ("index", "ff", "if")),
    ("middle", ("middle", "mf")),
    ("ring", ("ring", "rf")),
    ("little", ("little", "pinky", "lf")),
)
"""Finger names and the name fragments that identify them (``rh_ffdistal``, ``if_ds``, ``thumb_proximal``)."""


@dataclass(frozen=True)
class HandStructure:
    """What the kinematic tree says about a hand.

    Attributes:
        palm: the body where the finger chains branch (the palm link and the hand's root).
        fingers: finger name -> its links, distal -> proximal (bodies with geoms only).
        locked_joints: joints between the model's top body and the palm (a wrist, an arm):
            locked so that the palm is the free root the pipeline moves.
        notes: what was guessed and should be looked at.
    """

    palm: str
    fingers: dict[str, list[str]]
    locked_joints: list[str]
    notes: list[str]


def load_model(model: dict[str, Any]) -> Any:
    """The MuJoCo model of a description's ``model`` field (``{"menagerie", "entry"}`` or ``{"file"}``)."""
    import mujoco

    from dexonomy_core.hand.assets import resolve_model_file
    from dexonomy_core.hand.schema import FileSource, MenagerieSource

    source = MenagerieSource(**model) if "menagerie" in model else FileSource(**model)
    path = resolve_model_file(source, Path.cwd())
    if not path.is_file():
        raise ConfigError(f"model file {path} does not exist", "check --model")
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except Exception as exc:
        raise ConfigError(
            f"{path} does not load in MuJoCo: {exc}".replace("\n", " "), "fix the model file"
        ) from None


def _finger_name(links: list[str], taken: set[str]) -> str | None:
    """The finger a chain's body names point to (tokens between separators or at the start)."""
    for name, tokens in FINGER_TOKENS:
        if name in taken:
            continue
        for token in tokens:
            pattern = rf"(^|[_\-.]){token}" if len(token) <= 2 else token
            if all(re.search(pattern, link.lower()) for link in links):
                return name
    return None


def infer_structure(model: Any, palm: str | None = None) -> HandStructure:
    """Palm, fingers and wrist joints of a hand model from its kinematic tree.

    Args:
        model: the ``mujoco.MjModel``.
        palm: the palm body, when the guess (where the chains branch) is wrong.

    Raises:
        UnknownNameError: ``palm`` is not a body of the model.
        HandDescriptionError: the tree has fewer than two finger chains below the palm.
    """
    children: dict[int, list[int]] = {b: [] for b in range(model.nbody)}
    for b in range(1, model.nbody):
        children[int(model.body_parentid[b])].append(b)
    names = [model.body(b).name for b in range(model.nbody)]
    if palm is not None:
        if palm not in names:
            raise UnknownNameError("body", palm, [n for n in names if n != "world"])
        palm_id = names.index(palm)
    else:
        if len(children[0]) != 1:
            raise HandDescriptionError(
                f"the model has {len(children[0])} bodies under the world, not one hand: its palm was "
                "merged into the world (MuJoCo fuses a URDF's fixed base link) or it holds several robots",
                "give the palm with --palm, or an MJCF whose hand hangs from one body (e.g. a Menagerie hand)",
            )
        palm_id = children[0][0]
        while len(children[palm_id]) == 1:  # down an arm or a wrist to where the fingers branch
            palm_id = children[palm_id][0]
    has_geom = {int(model.geom_bodyid[g]) for g in range(model.ngeom)}
    chains: list[list[str]] = []
    for first in children[palm_id]:
        chain, b = [], first
        while True:
            if b in has_geom:
                chain.append(names[b])
            if len(children[b]) != 1:
                break
            b = children[b][0]
        if chain:
            chains.append(chain[::-1])  # distal -> proximal
    if len(chains) < 2:
        raise HandDescriptionError(
            f"found {len(chains)} finger chain(s) below body {names[palm_id]!r}",
            "give the palm body with --palm (the body the fingers hang from)",
        )
    fingers: dict[str, list[str]] = {}
    notes: list[str] = []
    for k, chain in enumerate(chains):
        name = _finger_name(chain, set(fingers)) or f"finger_{k}"
        fingers[name] = chain
    unnamed = [n for n in fingers if n.startswith("finger_")]
    if unnamed:
        notes.append(
            f"fingers {', '.join(unnamed)} could not be named from their links: rename them in hand.yaml"
        )
    if "thumb" not in fingers:
        notes.append("no finger was recognised as the thumb: name the opposing finger 'thumb' in hand.yaml")
    above: list[int] = []
    b = palm_id
    while b != 0:
        above.append(b)
        b = int(model.body_parentid[b])
    locked = [
        model.joint(j).name
        for j in range(model.njnt)
        if int(model.jnt_bodyid[j]) in above and model.jnt_type[j] in (2, 3)
    ]
    if locked:
        notes.append(
            f"joints above the fingers are locked (the palm is the root the pipeline moves): {', '.join(locked)}"
        )
    return HandStructure(names[palm_id], fingers, locked, notes)


def rotor_inertia(hand: Any) -> tuple[dict[str, float] | None, str | None]:
    """The ``joint_dynamics`` a loaded hand needs, and a note saying why (``(None, None)``: none).

    A model without rotor inertia on its finger joints (common in models converted from URDF,
    and in Menagerie's LEAP) chatters under the validation's kp = 5 position actuators at the
    4 ms step, and its grasps slide off the object; such a hand gets :data:`ONBOARD_ARMATURE`.
    """
    import numpy as np

    model = hand.model
    dofs = [int(model.jnt_dofadr[j]) for j in range(model.njnt) if model.jnt_type[j] != 0]  # not free
    if not dofs:
        return None, None
    least = float(np.min(model.dof_armature[dofs]))
    if least >= MIN_ARMATURE:
        return None, None
    note = (
        f"the model's finger joints have (almost) no rotor inertia (armature {least:g} kg m2): "
        f"joint_dynamics.armature is set to {ONBOARD_ARMATURE:g}, without which grasps chatter "
        "and slide off in validation (measured on LEAP: 0 of 51 validated, 47 with it)"
    )
    return {"armature": ONBOARD_ARMATURE}, note


def describe_hand(
    name: str, model: dict[str, Any], structure: HandStructure, description: str, work_dir: Path
) -> tuple[dict[str, Any], list[str]]:
    """A complete hand description (a dict ready for YAML) and notes on what was added: the
    structure, the joint dynamics the model lacks (:func:`rotor_inertia`), and the geometry
    that :func:`~dexonomy_core.hand.checks.suggest_geometry` derives from the collision geoms.

    Args:
        name: the hand's name (``name:`` and the registered name).
        model: the description's ``model`` field.
        structure: from :func:`infer_structure`.
        description: one line for ``description:``.
        work_dir: a folder where the minimal description is written to be loaded.
    """
    import yaml

    from dexonomy_core.hand import load_hand
    from dexonomy_core.hand.checks import suggest_geometry

    minimal: dict[str, Any] = {
        "schema_version": 1,
        "name": name,
        "description": description,
        "model": model,
        "root_body": structure.palm,
    }
    if structure.locked_joints:
        minimal["locked_joints"] = list(structure.locked_joints)
    minimal["fingers"] = [
        {"name": f, "links": links, "tip_link": links[0]} for f, links in structure.fingers.items()
    ]
    minimal["palm_links"] = [structure.palm]
    minimal.update({"palm_normal": [0, 0, 1], "grasp_centre": [0, 0, 0]})  # replaced below
    work_dir.mkdir(parents=True, exist_ok=True)
    path = work_dir / "hand.yaml"
    path.write_text(yaml.safe_dump(minimal, sort_keys=False))
    notes = []
    loaded = load_hand(path)
    dynamics, note = rotor_inertia(loaded)
    if dynamics is not None and note is not None:
        minimal["joint_dynamics"] = dynamics
        notes.append(note)
    minimal["root_frames"] = {MODEL_FRAME: _frame_dict(loaded.root_frame(MODEL_FRAME))}
    notes.append(
        f"root frame: {structure.palm} sits at {minimal['root_frames'][MODEL_FRAME]} in the model file's"
        " world frame (grasp files of tools that load this file put their free joint there)"
    )
    path.write_text(yaml.safe_dump(minimal, sort_keys=False))
    return {**minimal, **suggest_geometry(load_hand(path))}, notes


def _frame_dict(pose: Any) -> dict[str, list[float]]:
    """A ``root_frames`` entry (rounded to 0.1 µm and 1e-7) from a (7,) pose."""
    return {
        "pos": [round(float(x), 7) + 0.0 for x in pose[:3]],
        "quat": [round(float(x), 7) + 0.0 for x in pose[3:]],
    }


def package_names(name: str) -> tuple[str, str]:
    """(distribution name, module name) of a hand's plugin package: ``dexonomy-hand-leap``,
    ``dexonomy_hand_leap``."""
    return f"dexonomy-hand-{name.replace('_', '-')}", f"dexonomy_hand_{name}"


def write_hand_package(out: Path, name: str, description: dict[str, Any], notes: list[str]) -> Path:
    """Lay out a plugin package registering the hand and its template folder; returns the
    hand.yaml written.

    ``out/pyproject.toml`` declares the entry point (group ``dexonomy``);
    ``out/<module>/__init__.py`` implements ``dexonomy_register_hands`` and
    ``dexonomy_register_taxonomy``; ``out/<module>/hands/<name>/hand.yaml`` is the description;
    ``out/<module>/templates/<name>/`` is where the hand's templates go.
    """
    import yaml

    dist, module = package_names(name)
    pkg = out / module
    hand_dir = pkg / "hands" / name
    templates = pkg / "templates" / name
    hand_dir.mkdir(parents=True, exist_ok=True)
    templates.mkdir(parents=True, exist_ok=True)
    header = "".join(f"# NOTE: {n}\n" for n in notes)
    hand_yaml = hand_dir / "hand.yaml"
    hand_yaml.write_text(
        f"# {name}: written by `dexonomy add-hand`; check it with `dexonomy hands check {name}`.\n"
        + header
        + yaml.safe_dump(description, sort_keys=False, width=110)
    )
    (templates / "README.md").write_text(
        f"Templates of {name}: `<slug>[_<variant>].yaml`, e.g. `fingertip.yaml`; author them with\n"
        f"`dexonomy templates new --hand {name} ...` (see dexonomy's taxonomy/README.md).\n"
    )
    (pkg / "__init__.py").write_text(
        textwrap.dedent(
            f'''\
            """dexonomy plugin: the {name} hand and its grasp templates."""

            from pathlib import Path

            from dexonomy_core.hookspecs import hookimpl

            HERE = Path(__file__).resolve().parent


            @hookimpl
            def dexonomy_register_hands(registry):
                registry.add("{name}", HERE / "hands" / "{name}" / "hand.yaml")


            @hookimpl
            def dexonomy_register_taxonomy(registry):
                registry.add_template_dir(HERE / "templates")
            '''
        )
    )
    (out / "pyproject.toml").write_text(
        textwrap.dedent(
            f"""\
            [build-system]
            requires = ["setuptools>=68"]
            build-backend = "setuptools.build_meta"

            [project]
            name = "{dist}"
            version = "0.1.0"
            description = "The {name} hand for dexonomy"
            requires-python = ">=3.10"
            dependencies = ["dexonomy"]

            [project.entry-points.dexonomy]
            {name} = "{module}"

            [tool.setuptools.packages.find]
            include = ["{module}*"]

            [tool.setuptools.package-data]
            "*" = ["**/*.yaml", "**/*.md"]
            """
        )
    )
    return hand_yaml
