"""The annotation web app: a viser server with a grasp mode and a template mode.

::

    app = AnnotateApp("shadow", "prepared_objects", out_dir="annotations")
    print(app.url)      # open it in a browser
    ...
    app.close()

Both modes share one server and one worker thread (synthesis, IK, checks and thumbnails run
there, one at a time); a click in the 3D view goes to the mode shown. Templates promoted or
saved under ``out_dir/templates/<hand>/`` in earlier sessions join the library at start.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from dexonomy_core.errors import ConfigError

MODES = ("Grasp", "Template")


class AnnotateApp:
    """A running annotation server.

    Args:
        hand: registered hand name or hand.yaml path.
        objects_dir: folder of prepared objects.
        out_dir: where saved grasps and templates go by default.
        host: interface to bind (``127.0.0.1``: this machine only).
        port: TCP port (viser takes the next free one if it is taken; see :attr:`url`).
        device: Warp device of the alignment.
        budget_s: seconds a click may take.
        jobs: validation processes.
        registries: plugin registries (default: the installed plugins').
    """

    def __init__(
        self,
        hand: str,
        objects_dir: str | Path,
        *,
        out_dir: str | Path = "annotations",
        host: str = "127.0.0.1",
        port: int = 8080,
        device: str = "cpu",
        budget_s: float = 5.0,
        jobs: int = 1,
        registries: Any = None,
    ) -> None:
        import viser
        from dexonomy_plugins.annotate.grasp_panel import GraspPanel
        from dexonomy_plugins.annotate.template_panel import TemplatePanel

        from dexonomy_core.grasp_at import GraspAtSession
        from dexonomy_core.objects.folder import prepared_object_records

        objects_dir = Path(objects_dir)
        if not objects_dir.is_dir() or not prepared_object_records(objects_dir):
            raise ConfigError(
                f"{objects_dir} holds no prepared object",
                "prepare meshes first: dexonomy objects prepare MESHES... --out DIR",
            )
        self.out_dir = Path(out_dir).resolve()
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="dexonomy-annotate")
        self.session = GraspAtSession(hand, objects_dir, device=device, jobs=jobs, registries=registries)
        self._add_saved_templates()
        self.server = viser.ViserServer(host=host, port=port, verbose=False)
        self.server.gui.configure_theme(control_width="large", dark_mode=False)
        self.mode_buttons = self.server.gui.add_button_group("Mode", options=MODES)
        self.grasp = GraspPanel(self.server, self.session, self.out_dir, self.worker, budget_s=budget_s)
        self.template = TemplatePanel(
            self.server, self.session.hand, self.session.library, self.out_dir, self.worker
        )
        self.mode = MODES[0]
        self.template.visible = False
        self.mode_buttons.on_click(lambda event: self.set_mode(str(event.target.value)))
        self.server.scene.on_click()(self._clicked)
        self.server.on_client_connect(lambda client: self._panel().focus_camera(client))

    @property
    def url(self) -> str:
        return f"http://{self.server.get_host()}:{self.server.get_port()}"

    def _panel(self) -> Any:
        return self.grasp if self.mode == "Grasp" else self.template

    def _add_saved_templates(self) -> None:
        from dexonomy_core.templates import load_template

        folder = self.out_dir / "templates" / self.session.hand.name
        names = {t.name for t in self.session.library}
        for path in sorted(folder.glob("*.yaml")) if folder.is_dir() else []:
            if path.stem not in names:
                try:
                    self.session.library.add(load_template(path, self.session.hand))
                except Exception:  # a broken file of an earlier session is skipped
                    continue

    def set_mode(self, mode: str) -> None:
        """Show one mode (``Grasp`` or ``Template``) and point every browser's camera at it."""
        if mode not in MODES:
            raise ConfigError(f"no mode {mode!r}", f"pick one of: {', '.join(MODES)}")
        self.mode = mode
        self.grasp.visible = mode == "Grasp"
        self.template.visible = mode == "Template"
        for client in self.server.get_clients().values():
            self._panel().focus_camera(client)

    def _clicked(self, event: Any) -> None:
        panel = self._panel()
        panel._guarded(lambda: panel.on_click(event.ray_origin, event.ray_direction))

    def close(self) -> None:
        """Stop the server, the worker and the session's stages."""
        self.server.stop()
        self.worker.shutdown(wait=True, cancel_futures=True)
        self.session.close()

    def __enter__(self) -> AnnotateApp:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
