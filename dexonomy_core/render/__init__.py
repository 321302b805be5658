"""Offscreen rendering: templates, grasps and a run's gallery (MuJoCo + EGL or OSMesa).

Example::

    from dexonomy_core.hand import load_hand
    from dexonomy_core.render import render_available, render_template, render_run, save_png
    from dexonomy_core.templates import TemplateLibrary

    ok, why = render_available()          # (False, reason) without EGL / OSMesa
    hand = load_hand("allegro")
    save_png(render_template(hand, TemplateLibrary(hand).get("fingertip_large")), "t.png")
    render_run("runs/demo", "runs/demo/gallery")   # <slug>.png per type + contact_sheet.png

On a CPU-only machine install ``libosmesa6`` (Debian) and the context is created through OSMesa;
``MUJOCO_GL=egl|osmesa`` forces a backend. Light imports only here: mujoco and Pillow are
imported inside the functions.
"""

from dexonomy_core.render.gallery import (
    RunRender,
    best_rows,
    grasp_markers,
    render_grasp,
    render_run,
    render_template,
    render_templates,
    save_png,
    template_markers,
)
from dexonomy_core.render.gl import RenderUnavailableError, backend_name, choose_backend, render_available
from dexonomy_core.render.scene import ContactMarker, RenderStyle, SceneObject, render_hand, view_rotation
from dexonomy_core.render.sheet import Tile, contact_sheet

__all__ = [
    "ContactMarker",
    "RenderStyle",
    "RenderUnavailableError",
    "RunRender",
    "SceneObject",
    "Tile",
    "backend_name",
    "best_rows",
    "choose_backend",
    "contact_sheet",
    "grasp_markers",
    "render_available",
    "render_grasp",
    "render_hand",
    "render_run",
    "render_template",
    "render_templates",
    "save_png",
    "template_markers",
    "view_rotation",
]
