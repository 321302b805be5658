"""Grasp mode: click a point on an object, pick a type, get validated grasps there.

A client of :class:`dexonomy_core.grasp_at.GraspAtSession`: the click becomes the session's
point (the prepared object's normalised frame), each round reports progress, and the grasps
found are drawn as the real hand on the object with their contacts. **Save** writes the grasp
shown as a dataset folder of ``synth``'s schema (the click and the type in its meta);
**Promote** turns it into a template with the registered evolve stage (what evolution does
with a validated grasp) and writes it as a template file, which the session then uses too.

Scene frame: the object frame in metres (the object at the chosen scale, centred).
"""

from __future__ import annotations

import threading
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from dexonomy_plugins.annotate.panel import Panel
from dexonomy_plugins.annotate.scene import CLICK_RGB, OBJECT_RGB, HandDrawing, Markers, ray_hit

from dexonomy_core.errors import DexonomyError

if TYPE_CHECKING:
    from dexonomy_core.grasp_at import GraspAtResult, GraspAtSession


@dataclass
class GraspState:
    """What the grasp mode shows, for the page and for tests."""

    object_id: str = ""
    scale: float = 0.1
    grasp_type: str = ""
    point: list[float] | None = None
    busy: bool = False
    message: str = ""
    grasps: list[Any] = field(default_factory=list)
    distances_m: list[float] = field(default_factory=list)
    shown: int = -1
    saved: list[str] = field(default_factory=list)
    promoted: list[str] = field(default_factory=list)
    errors: int = 0


def type_label(grasp_type: Any) -> str:
    """``#17 Index Finger Extension (precision)``, or a template group's name."""
    if grasp_type.number is None:
        return grasp_type.name
    return f"#{grasp_type.number} {grasp_type.name} ({grasp_type.group})"


def type_order(grasp_type: Any) -> tuple[int, str]:
    """Taxonomy types by number, then the template groups by name."""
    return (grasp_type.number if grasp_type.number is not None else 10**6, grasp_type.slug)


class GraspPanel(Panel):
    """The grasp mode's controls and scene content.

    Args:
        server: the viser server.
        session: an open targeted-synthesis session (hand, objects, warm stages).
        out_dir: where saved grasps (``grasps/``) and promoted templates
            (``templates/<hand>/``) go unless changed in the page.
        worker: the one thread that runs synthesis and rendering (the session is not
            thread-safe).
        budget_s: seconds a click may take.
        count: grasps kept per click.
    """

    def __init__(
        self,
        server: Any,
        session: GraspAtSession,
        out_dir: Path,
        worker: ThreadPoolExecutor,
        *,
        budget_s: float = 5.0,
        count: int = 5,
    ) -> None:
        from dexonomy_core.taxonomy import resolve_grasp_type

        self.server, self.session, self.worker = server, session, worker
        self.budget_s, self.count = budget_s, count
        self.state = GraspState()
        self._lock = threading.Lock()
        self._object_mesh: Any = None
        self._object_handle: Any = None
        self._thumbs: dict[str, np.ndarray | None] = {}
        kinds = sorted((resolve_grasp_type(s, session.taxonomy) for s in session.types()), key=type_order)
        self.labels = {type_label(t): t.slug for t in kinds}
        ids = sorted(session.objects)
        gui = server.gui
        self.folder = gui.add_folder("Grasp at a point")
        with self.folder:
            self.object_dd = gui.add_dropdown(
                "Object", options=ids or ["(none)"], initial_value=ids[0] if ids else "(none)"
            )
            self.scale_in = gui.add_slider("Scale (m)", min=0.03, max=0.25, step=0.005, initial_value=0.1)
            labels = list(self.labels) or ["(no templates)"]
            self.type_dd = gui.add_dropdown("Type", options=labels, initial_value=labels[0])
            self.thumb = gui.add_image(np.full((120, 160, 3), 255, np.uint8), label="Template")
            self.status = gui.add_markdown("Click on the object to ask for grasps there.")
            self.prev_btn = gui.add_button("Previous grasp")
            self.next_btn = gui.add_button("Next grasp")
            self.dataset_in = gui.add_text("Dataset folder", initial_value=str(out_dir / "grasps"))
            self.save_btn = gui.add_button("Save grasp")
            self.templates_in = gui.add_text("Template folder", initial_value=str(out_dir / "templates"))
            self.promote_btn = gui.add_button("Promote to template")
        self.hand = HandDrawing(server, session.hand, name="/grasp/hand")
        self.hand.visible = False
        self.contacts = Markers(server, "/grasp/contacts")
        self.click = Markers(server, "/grasp/click")
        self.object_dd.on_update(lambda _: self._load_object())
        self.scale_in.on_update(lambda _: self._load_object())
        self.type_dd.on_update(lambda _: self._type_changed())
        self.prev_btn.on_click(lambda _: self.show(self.state.shown - 1))
        self.next_btn.on_click(lambda _: self.show(self.state.shown + 1))
        self.save_btn.on_click(lambda _: self._guarded(self.save))
        self.promote_btn.on_click(lambda _: self._guarded(self.promote))
        self._load_object()
        self._type_changed()

    @Panel.visible.setter
    def visible(self, value: bool) -> None:
        self.folder.visible = value
        if self._object_handle is not None:
            self._object_handle.visible = value
        self.hand.visible = value and self.state.shown >= 0
        if not value:
            self.contacts.clear()
            self.click.clear()
        elif self.state.shown >= 0:
            self.show(self.state.shown)

    def focus_camera(self, client: Any) -> None:
        """Look at the object from its front, a few sizes away."""
        d = 3.0 * self.state.scale
        client.camera.position = (d, -d, 0.6 * d)
        client.camera.look_at = (0.0, 0.0, 0.0)
        client.camera.up_direction = (0.0, 0.0, 1.0)

    def _load_object(self) -> None:
        import trimesh

        from dexonomy_core.objects.mesh_io import read_obj

        oid = str(self.object_dd.value)
        obj = self.session.objects.get(oid)
        if obj is None:
            self._say("This folder has no prepared object.")
            return
        scale = float(self.scale_in.value)
        vertices, faces = read_obj(Path(obj.folder) / obj.query_mesh)
        mesh = trimesh.Trimesh(np.asarray(vertices) * scale, faces, process=False)
        self._object_mesh = mesh
        self._object_handle = self.server.scene.add_mesh_simple(
            "/grasp/object",
            vertices=np.asarray(mesh.vertices, np.float32),
            faces=np.asarray(mesh.faces, np.int32),
            color=OBJECT_RGB,
            opacity=0.85,
        )
        self.state.object_id, self.state.scale = oid, scale
        self._clear_grasps()
        self._say(f"**{oid}** at {scale:.3f} m: click on it to ask for grasps there.")

    def _clear_grasps(self) -> None:
        self.state.grasps, self.state.distances_m, self.state.shown = [], [], -1
        self.hand.visible = False
        self.contacts.clear()

    def _type_changed(self) -> None:
        slug = self.labels.get(str(self.type_dd.value), "")
        self.state.grasp_type = slug
        if slug and slug not in self._thumbs:
            self.worker.submit(self._render_thumb, slug)
        elif slug:
            self._set_thumb(self._thumbs[slug])

    def _render_thumb(self, slug: str) -> None:
        """The type's first template drawn offscreen (skipped where no OpenGL is available)."""
        from dexonomy_core.render import RenderStyle, render_template

        try:
            template = next(t for t in self.session.library if t.grasp_type == slug and t.n_evo == 0)
            image = render_template(
                self.session.hand, template, RenderStyle(width=160, height=120, shadows=False)
            )
        except Exception:  # no OpenGL here: the page shows no thumbnail
            image = None
        self._thumbs[slug] = image
        if self.state.grasp_type == slug:
            self._set_thumb(image)

    def _set_thumb(self, image: np.ndarray | None) -> None:
        self.thumb.visible = image is not None
        if image is not None:
            self.thumb.image = image

    # ----------------------------------------------------------------- clicks

    def on_click(self, origin: Any, direction: Any) -> Future[Any] | None:
        """A click in the scene: on the object, ask for grasps there; elsewhere, say so."""
        if self._object_mesh is None:
            self._say("Pick an object first.")
            return None
        hit = ray_hit(self._object_mesh, origin, direction)
        if hit is None:
            self._say("That click missed the object: click on its surface.")
            return None
        if not self.state.grasp_type:
            self._say(f"Hand {self.session.hand.name} has no template of any type.")
            return None
        with self._lock:
            if self.state.busy:
                self._say("Still working on the last click...")
                return None
            self.state.busy = True
        point = hit / self.state.scale
        self.state.point = [float(x) for x in point]
        self.click.show([hit], radius=0.004, color=CLICK_RGB)
        self._clear_grasps()
        self._say(f"Looking for **{self.type_dd.value}** grasps at the click...")
        return self.worker.submit(self._synthesise, point)

    def _synthesise(self, point: np.ndarray) -> None:
        st = self.state

        def progress(found: GraspAtResult) -> None:
            self._say(
                f"Round {found.rounds}: {len(found.grasps)} validated of {len(found.attempts)} attempts, "
                f"{found.seconds:.1f} s"
            )

        try:
            found = self.session.grasp_at(
                st.object_id,
                point,
                st.grasp_type,
                scale=st.scale,
                budget_s=self.budget_s,
                count=self.count,
                on_round=progress,
            )
            st.grasps, st.distances_m = list(found.grasps), list(found.distances_m)
            if found.grasps:
                self.show(0)
            else:
                self._say(
                    f"No validated grasp in {found.seconds:.1f} s ({len(found.attempts)} attempts): "
                    "try another point, type or scale."
                )
        except DexonomyError as exc:
            st.errors += 1
            self._say(f"**Error:** {exc}")
        except Exception as exc:  # a failing object must not kill the server
            st.errors += 1
            self._say(f"**Error:** {type(exc).__name__}: {exc}")
        finally:
            st.busy = False

    def show(self, index: int) -> None:
        """Draw grasp ``index`` (wrapping) of the last click."""
        from dexonomy_core.so3 import pose_inverse, pose_multiply

        st = self.state
        if not st.grasps:
            return
        index %= len(st.grasps)
        st.shown = index
        g = st.grasps[index]
        T_obj_world = pose_inverse(np.asarray(g.T_world_obj, float))
        root = pose_multiply(T_obj_world, np.asarray(g.grasp.root_pose, float))
        self.hand.set_pose(root, dict(zip(g.joint_names, g.grasp.qpos, strict=True)))
        self.hand.visible = True
        self.contacts.show([np.asarray(c.point_obj, float) for c in g.contacts], radius=0.004)
        m = g.metrics or {}
        self._say(
            f"Grasp **{index + 1} of {len(st.grasps)}** — nearest contact {st.distances_m[index] * 1e3:.1f} mm "
            f"from the click; {len(g.contacts)} contacts, CLN {m.get('cln', float('nan')):.0f}, "
            f"template `{g.template}`"
        )

    # ----------------------------------------------------------------- save / promote

    def _current(self) -> Any:
        st = self.state
        if st.shown < 0 or not st.grasps:
            raise _NothingShown()
        return st.grasps[st.shown]

    def save(self) -> Path:
        """Write the grasp shown as a dataset folder (``synth``'s schema, the click in its meta)."""
        from dexonomy_core.grasp_at import GraspAtResult, write_result

        g, st = self._current(), self.state
        root = Path(str(self.dataset_in.value)).expanduser()
        k = 0
        while (out := root / f"{st.object_id}_{st.grasp_type}_{k:03d}").exists():
            k += 1
        one = GraspAtResult(grasps=[g], attempts=[g], distances_m=[st.distances_m[st.shown]], seconds=0.0)
        write_result(
            out,
            one,
            hand=self.session.hand.name,
            object_id=st.object_id,
            point=st.point,
            grasp_type=st.grasp_type,
            scale=st.scale,
            objects_dir=self.session.objects_dir,
        )
        st.saved.append(str(out))
        self._say(f"Saved to `{out}`.")
        return out

    def promote(self) -> Path:
        """Turn the grasp shown into a template file (the evolve stage's rule) and use it."""
        import dataclasses

        from dexonomy_core.errors import ConfigError
        from dexonomy_core.templates import template_to_yaml

        g, st = self._current(), self.state
        regs = self.session.registries
        stage = regs.stages.get_stage("evolve", regs.stages.default_name("evolve", "cpu"))({})
        stage.bind(self.session.library)
        result = stage.run([g])
        if not result.output:
            reason = result.drops[0].reason if result.drops else "the evolve stage kept nothing"
            raise ConfigError(f"cannot promote this grasp: {reason}", "pick a validated grasp of a template")
        folder = Path(str(self.templates_in.value)).expanduser() / self.session.hand.name
        folder.mkdir(parents=True, exist_ok=True)
        k = 0
        while (path := folder / f"{st.grasp_type}_annotated{k}.yaml").exists() or path.stem in {
            t.name for t in self.session.library
        }:
            k += 1
        template = dataclasses.replace(result.output[0], name=path.stem)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(template_to_yaml(template, notes=f"promoted in dexonomy annotate from grasp {g.id}"))
        tmp.replace(path)
        self.session.library.add(template)
        st.promoted.append(str(path))
        self._say(f"Promoted to template `{path}` (now in this session's library).")
        return path


class _NothingShown(DexonomyError):
    def __init__(self) -> None:
        super().__init__("no grasp is shown", "click on the object and wait for a grasp first")
