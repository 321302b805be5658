"""Template mode: pose a hand and place its contacts with the mouse, checked live, saved as YAML.

What ``dexonomy templates new`` / ``edit`` do from the command line: joints set with sliders
(one per driving joint; coupled joints follow, :mod:`dexonomy_core.hand.coupling`) or by
dragging fingertip targets (inverse kinematics with mink, as ``--ik``); contacts placed by
clicking a link (the point on its collision surface, the normal out of it); the checks of
``dexonomy templates check`` after every change; **Save** writes the template file.

Scene frame: the hand's root frame (the template's frame), metres.
"""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from dexonomy_plugins.annotate.panel import Panel
from dexonomy_plugins.annotate.scene import HandDrawing, Markers

from dexonomy_core.errors import ConfigError, DexonomyError

if TYPE_CHECKING:
    from dexonomy_core.hand import LoadedHand
    from dexonomy_core.records import Contact, GraspTemplate

NEW = "(new template)"
IDENTITY = np.array([0, 0, 0, 1, 0, 0, 0], float)


@dataclass
class TemplateState:
    """What the template mode holds, for the page and for tests."""

    grasp_type: str = ""
    joints: dict[str, float] = field(default_factory=dict)
    contacts: list[Contact] = field(default_factory=list)
    checks: list[Any] = field(default_factory=list)
    message: str = ""
    saved: list[str] = field(default_factory=list)
    errors: int = 0


class TemplatePanel(Panel):
    """The template mode's controls and scene content.

    Args:
        server: the viser server.
        hand: the loaded hand.
        library: its template library (the templates offered for editing).
        out_dir: default folder of saved templates (``templates/<hand>/``).
        worker: the thread that runs IK and checks.
    """

    def __init__(
        self, server: Any, hand: LoadedHand, library: Any, out_dir: Path, worker: ThreadPoolExecutor
    ) -> None:
        from dexonomy_plugins.annotate.grasp_panel import type_label

        from dexonomy_core.hand.coupling import driving_joints
        from dexonomy_core.taxonomy import default_taxonomy
        from dexonomy_core.templates.authoring import full_joints

        self.server, self.hand, self.library, self.worker = server, hand, library, worker
        self.out_dir = out_dir / "templates" / hand.name
        self.state = TemplateState(joints=full_joints(hand, {}))
        self._suppress = False
        self._check_pending = threading.Event()
        taxonomy = default_taxonomy()
        self.labels = {type_label(t): t.slug for t in taxonomy.types}
        for g in taxonomy.template_groups:
            self.labels.setdefault(type_label(g), g.slug)
        self.templates = {t.name: t for t in library if t.n_evo == 0}
        m = hand.model
        gui = server.gui
        self.folder = gui.add_folder("Template authoring")
        with self.folder:
            self.template_dd = gui.add_dropdown(
                "Open template", options=[NEW, *sorted(self.templates)], initial_value=NEW
            )
            labels = list(self.labels)
            self.type_dd = gui.add_dropdown("Type", options=labels, initial_value=labels[0])
            self.ik_cb = gui.add_checkbox("Drag fingertips (IK)", initial_value=False)
            self.contact_cb = gui.add_checkbox("Click links to add contacts", initial_value=True)
            self.undo_btn = gui.add_button("Remove last contact")
            self.clear_btn = gui.add_button("Clear contacts")
            self.contacts_md = gui.add_markdown("No contacts yet: click on a link.")
            self.checks_md = gui.add_markdown("")
            self.file_in = gui.add_text("File", initial_value=str(self.out_dir / "new.yaml"))
            self.save_btn = gui.add_button("Save template")
            self.status = gui.add_markdown("")
            self.joints_folder = gui.add_folder("Joints (rad)")
        self.sliders: dict[str, Any] = {}
        with self.joints_folder:
            for j in driving_joints(hand):
                jid = m.joint(j).id
                lo, hi = (float(x) for x in m.jnt_range[jid]) if m.jnt_limited[jid] else (-np.pi, np.pi)
                slider = gui.add_slider(j, min=lo, max=hi, step=0.005, initial_value=self.state.joints[j])
                slider.on_update(lambda _, j=j: self._slider_moved(j))
                self.sliders[j] = slider
        self.drawing = HandDrawing(server, hand, name="/template/hand")
        self.markers = Markers(server, "/template/contacts")
        self._targets: dict[str, Any] = {}
        self.template_dd.on_update(lambda _: self._guarded(self._open))
        self.type_dd.on_update(lambda _: self._type_changed())
        self.ik_cb.on_update(lambda _: self._toggle_ik())
        self.undo_btn.on_click(lambda _: self._edit_contacts(self.state.contacts[:-1]))
        self.clear_btn.on_click(lambda _: self._edit_contacts([]))
        self.save_btn.on_click(lambda _: self._guarded(self.save))
        self._type_changed()
        self._redraw()

    @Panel.visible.setter
    def visible(self, value: bool) -> None:
        self.folder.visible = value
        self.drawing.visible = value
        for h in self._targets.values():
            h.visible = value
        if value:
            self._redraw()
        else:
            self.markers.clear()

    def focus_camera(self, client: Any) -> None:
        """Look at the whole hand."""
        centre, radius = self.drawing.bounds()
        client.camera.position = tuple(float(x) for x in centre + 2.2 * radius * np.array([0.6, -0.6, 0.5]))
        client.camera.look_at = tuple(float(x) for x in centre)
        client.camera.up_direction = (0.0, 0.0, 1.0)

    def template(self) -> GraspTemplate:
        """The template as the page holds it now."""
        from dexonomy_core.templates.authoring import build_template

        name = Path(str(self.file_in.value)).stem or "new"
        return build_template(self.hand, self.state.grasp_type, name, self.state.joints, self.state.contacts)

    # ----------------------------------------------------------------- joints

    def set_joints(self, joints: dict[str, float]) -> None:
        """Set joints (radians; followers recomputed), the sliders and the drawing."""
        from dexonomy_core.hand.coupling import coupled

        self.state.joints = coupled(self.hand, {**self.state.joints, **joints})
        self._suppress = True
        try:
            for j, s in self.sliders.items():
                s.value = float(np.clip(self.state.joints[j], s.min, s.max))
        finally:
            self._suppress = False
        self._redraw()

    def _slider_moved(self, joint: str) -> None:
        if self._suppress:
            return
        self.set_joints({joint: float(self.sliders[joint].value)})

    def _redraw(self) -> None:
        self.drawing.set_pose(IDENTITY, self.state.joints)
        contacts = self.state.contacts
        points = [self.drawing.link_to_world(c.link, c.point) for c in contacts]
        normals = [self.drawing.link_rotation(c.link) @ np.asarray(c.normal, float) for c in contacts]
        if self.visible:
            self.markers.show(points, normals)
        for link, handle in self._targets.items():  # each target follows its tip
            handle.position = tuple(float(x) for x in self.drawing.link_to_world(link, np.zeros(3)))
        self._schedule_checks()

    # ----------------------------------------------------------------- IK targets

    def _toggle_ik(self) -> None:
        if not self.ik_cb.value:
            for h in self._targets.values():
                h.remove()
            self._targets.clear()
            return
        for f in self.hand.description.fingers:
            link = f.tip_link
            pos = self.drawing.link_to_world(link, np.zeros(3))
            handle = self.server.scene.add_transform_controls(
                f"/template/targets/{link}",
                scale=0.04,
                disable_rotations=True,
                position=tuple(float(x) for x in pos),
            )
            handle.on_update(lambda _, link=link: self._target_moved(link))
            self._targets[link] = handle

    def _target_moved(self, link: str) -> None:
        targets = {k: np.asarray(h.position, float) for k, h in self._targets.items()}
        self.worker.submit(self._solve_ik, link, targets)

    def _solve_ik(self, moved: str, targets: dict[str, np.ndarray]) -> None:
        from dexonomy_core.templates.ik import solve_keypoint_ik

        try:
            solved, residual = solve_keypoint_ik(self.hand, targets, self.state.joints, iterations=150)
            self.set_joints({k: v for k, v in solved.items() if k in self.hand.joint_names})
            self._say(f"IK: {moved} within {residual.get(moved, float('nan')) * 1e3:.1f} mm of its target")
        except Exception as exc:
            self.state.errors += 1
            self._say(f"**IK failed:** {exc}")

    # ----------------------------------------------------------------- contacts

    def on_click(self, origin: Any, direction: Any) -> None:
        """A click in the scene: on a link, add a contact there (when contact placing is on)."""
        from dexonomy_core.records import Contact
        from dexonomy_core.templates.geometry import surface_normal_at

        if not self.contact_cb.value:
            return
        pick = self.drawing.pick_link(origin, direction)
        if pick is None:
            self._say("That click missed the hand: click on a link to put a contact there.")
            return
        try:
            normal, _ = surface_normal_at(self.hand, pick.link, pick.point_link)
        except DexonomyError as exc:
            self._say(f"**Error:** {exc}")
            return
        contact = Contact(link=pick.link, point=pick.point_link, normal=np.asarray(normal, float))
        self._edit_contacts([*self.state.contacts, contact])

    def _edit_contacts(self, contacts: list[Contact]) -> None:
        self.state.contacts = list(contacts)
        rows = [
            f"{i + 1}. `{c.link}` at {np.round(np.asarray(c.point) * 1e3, 1).tolist()} mm"
            for i, c in enumerate(contacts)
        ]
        self.contacts_md.content = "\n".join(rows) if rows else "No contacts yet: click on a link."
        self._redraw()

    # ----------------------------------------------------------------- checks

    def _schedule_checks(self) -> None:
        if not self._check_pending.is_set():
            self._check_pending.set()
            self.worker.submit(self._run_checks)

    def _run_checks(self) -> None:
        from dexonomy_core.templates import check_template

        self._check_pending.clear()
        if not self.state.contacts:
            self.state.checks = []
            self.checks_md.content = "Checks run once the template has contacts."
            return
        try:
            results = check_template(self.hand, self.template())
        except DexonomyError as exc:
            self.state.checks = []
            self.checks_md.content = f"**Checks:** {exc}"
            return
        self.state.checks = results
        bad = [r for r in results if not r.ok]
        head = (
            f"**Checks: all {len(results)} pass**"
            if not bad
            else f"**Checks: {len(bad)} of {len(results)} fail**"
        )
        lines = [f"- {r.check} {r.subject}: {r.detail}" for r in bad[:12]]
        self.checks_md.content = "\n".join([head, *lines])

    # ----------------------------------------------------------------- open / save

    def _type_changed(self) -> None:
        previous = self.state.grasp_type
        self.state.grasp_type = self.labels[str(self.type_dd.value)]
        path = Path(str(self.file_in.value))
        if path.stem in ("new", f"{previous}_mine"):  # a file name the page chose: follow the type
            self.file_in.value = str(path.with_name(f"{self.state.grasp_type}_mine.yaml"))
        self._schedule_checks()

    def _open(self) -> None:
        """Load the template chosen in the dropdown (or start a new one)."""
        from dexonomy_core.templates.authoring import full_joints

        name = str(self.template_dd.value)
        if name == NEW:
            self.state.contacts = []
            self.set_joints(full_joints(self.hand, {}))
            self._edit_contacts([])
            return
        t = self.templates[name]
        label = next((k for k, v in self.labels.items() if v == t.grasp_type), None)
        if label is not None:
            self.type_dd.value = label
        self.file_in.value = str(self.out_dir / f"{name}.yaml")  # the library's own file stays as it is
        self.set_joints(dict(t.joints))
        self._edit_contacts(list(t.contacts))
        self._say(f"Opened `{name}`.")

    def save(self) -> Path:
        """Check the template and write it to the file field's path."""
        from dexonomy_core.templates import check_template, template_to_yaml

        if not self.state.contacts:
            raise ConfigError(
                "the template has no contacts", "click on the links the grasp touches the object with"
            )
        path = Path(str(self.file_in.value)).expanduser()
        if path.suffix != ".yaml":
            raise ConfigError(f"{path.name} is not a .yaml file name", "name it <type slug>_<variant>.yaml")
        template = self.template()
        results = check_template(self.hand, template)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(template_to_yaml(template, notes="authored in dexonomy annotate"))
        tmp.replace(path)
        self.state.saved.append(str(path))
        bad = [r for r in results if not r.ok]
        self._say(
            f"Saved `{path}`"
            + (f" — {len(bad)} check(s) fail, see above." if bad else " — every check passes.")
        )
        return path
