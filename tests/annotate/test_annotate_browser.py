"""`dexonomy annotate` in a real browser: headless Chromium loads the page served on 127.0.0.1,
clicks on the object in the 3D view, picks a type and gets a validated grasp drawn on it; saves
and promotes it; authors a template with clicks; and survives clicks that cannot work."""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("viser")
pytestmark = pytest.mark.network

SCALE = 0.04


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait(condition, timeout: float, what: str) -> None:
    """Poll ``condition`` (an element re-rendered under it counts as not yet)."""
    from selenium.common.exceptions import StaleElementReferenceException

    end = time.monotonic() + timeout
    while True:
        try:
            if condition():
                return
        except StaleElementReferenceException:
            pass
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.2)


@pytest.fixture(scope="module")
def objects(demo_objects: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The demo objects and one whose convex pieces are gone (it fails when synthesised)."""
    root = tmp_path_factory.mktemp("annotate_objects")
    for child in demo_objects.iterdir():
        if child.is_dir():
            shutil.copytree(child, root / child.name)
    shutil.copytree(demo_objects / "sphere", root / "zz_broken")
    for piece in (root / "zz_broken" / "urdf" / "meshes").glob("*.obj"):
        piece.write_text("not a mesh\n")
    return root


@pytest.fixture(scope="module")
def app(objects: Path, tmp_path_factory: pytest.TempPathFactory):
    from dexonomy_plugins.annotate.app import AnnotateApp

    out = tmp_path_factory.mktemp("annotations")
    with AnnotateApp("allegro", objects, out_dir=out, port=_free_port(), budget_s=30) as a:
        a.grasp.object_dd.value = "sphere"
        a.grasp.scale_in.value = SCALE
        yield a


def _open(chrome, app):
    browser = chrome(1280, 800)
    n = len(app.server.get_clients())
    browser.get(app.url)
    _wait(lambda: len(app.server.get_clients()) > n, 60, "the page to connect")
    _wait(lambda: browser.find_elements("tag name", "canvas"), 30, "the 3D view")
    time.sleep(2.0)  # the scene arrives over the websocket
    return browser


def _canvas(browser):
    return max(browser.find_elements("tag name", "canvas"), key=lambda c: c.size["width"] * c.size["height"])


def _click_canvas(browser, dx: int = 0, dy: int = 0) -> None:
    from selenium.webdriver.common.action_chains import ActionChains

    ActionChains(browser).move_to_element_with_offset(_canvas(browser), dx, dy).click().perform()


def _label(browser, text: str):
    """The shown label ``text`` of a control (waiting for it to appear)."""
    found: list = []

    def shown() -> bool:
        found[:] = [
            lab for lab in browser.find_elements("tag name", "label") if " ".join(lab.text.split()) == text
        ]
        return bool(found)

    _wait(shown, 60, f"the control {text!r}")
    return found[0]


def _select(browser, label: str, option: str) -> None:
    """Pick ``option`` in the page's dropdown labelled ``label``."""
    target = _label(browser, label)
    browser.find_element("id", target.get_attribute("for")).click()
    _wait(
        lambda: any(
            o.get_attribute("textContent") == option
            for o in browser.find_elements("css selector", "[role=option]")
        ),
        30,
        f"option {option!r} of {label}",
    )
    next(
        o
        for o in browser.find_elements("css selector", "[role=option]")
        if o.get_attribute("textContent") == option
    ).click()


def _button(browser, text: str) -> None:
    next(b for b in browser.find_elements("tag name", "button") if b.text == text).click()


def _type_into(browser, label: str, text: str) -> None:
    field = _label(browser, label).find_element("xpath", "./ancestor::*[.//input][1]//input")
    field.clear()
    field.send_keys(text + "\n")


def _canvas_pixels(browser, path: Path) -> np.ndarray:
    from PIL import Image

    _canvas(browser).screenshot(str(path))
    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


def _page_text(browser) -> str:
    return str(browser.execute_script("return document.body.innerText"))


def test_a_click_on_the_object_in_the_browser_shows_a_validated_grasp_that_saves_and_promotes(
    app, chrome, tmp_path: Path
) -> None:
    from dexonomy_core.dataset import load_run

    browser = _open(chrome, app)
    _select(browser, "Type", "Fingertip")
    _wait(lambda: app.grasp.state.grasp_type == "fingertip", 30, "the type to reach the server")
    before = _canvas_pixels(browser, tmp_path / "before.png")
    assert before.std() > 5, "the 3D view is blank before the click"

    _click_canvas(browser)  # the camera looks at the object's centre
    _wait(lambda: app.grasp.state.point is not None, 20, "the click to reach the server")
    _wait(lambda: not app.grasp.state.busy, 120, "the synthesis")
    st = app.grasp.state
    assert st.grasps, st.message
    point_m = np.asarray(st.point) * SCALE
    assert (
        abs(np.linalg.norm(point_m) - SCALE * 0.577) < 0.004
    )  # on the sphere (radius 0.04 / AABB half-diagonal)
    assert all(g.success for g in st.grasps) and min(st.distances_m) < 0.015
    _wait(lambda: "Grasp 1 of" in _page_text(browser), 30, "the page to show the grasp")
    time.sleep(1.0)
    after = _canvas_pixels(browser, tmp_path / "after.png")
    changed = np.abs(after - before).max(axis=-1) > 40
    assert changed.mean() > 0.01, "the hand is not drawn"

    _button(browser, "Save grasp")
    _wait(lambda: app.grasp.state.saved, 20, "the save")
    run = load_run(app.grasp.state.saved[-1])
    (saved,) = run.grasps()
    assert saved.id == st.grasps[st.shown].id and saved.success
    meta = run.meta["grasp_at"]
    assert meta["point"] == pytest.approx(st.point) and meta["object_id"] == "sphere"

    _button(browser, "Promote to template")
    _wait(lambda: app.grasp.state.promoted, 20, "the promotion")
    path = Path(app.grasp.state.promoted[-1])
    assert path.stem in {t.name for t in app.session.library}
    check = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "templates", "check", str(path)],
        capture_output=True,
        text=True,
    )
    assert "Traceback" not in check.stderr and path.stem in check.stdout


def test_clicks_that_cannot_work_leave_a_message_and_the_server_keeps_answering(app, chrome) -> None:
    browser = _open(chrome, app)
    width = _canvas(browser).size["width"]
    _click_canvas(browser, -width // 2 + 40, 0)  # the left edge of the view: no object there
    _wait(lambda: "missed the object" in _page_text(browser), 20, "the miss message")

    _select(browser, "Object", "zz_broken")
    _wait(lambda: app.grasp.state.object_id == "zz_broken", 30, "the object to change")
    errors = app.grasp.state.errors
    _click_canvas(browser)
    _wait(lambda: app.grasp.state.errors > errors, 120, "the failing object's error")
    assert not app.grasp.state.busy
    _wait(lambda: "Error" in _page_text(browser), 30, "the error in the page")

    _select(browser, "Object", "sphere")  # the server still synthesises
    _wait(lambda: app.grasp.state.object_id == "sphere", 30, "the object to change back")
    chosen = app.grasp.state.grasp_type
    app.grasp.state.grasp_type = "19_distal_type"  # a page older than the hand's library
    errors = app.grasp.state.errors
    _click_canvas(browser)
    _wait(lambda: app.grasp.state.errors > errors, 60, "the missing template's error")
    _wait(lambda: "no template of 19_distal_type" in _page_text(browser), 30, "the error in the page")
    app.grasp.state.grasp_type = chosen
    assert app.session.grasp_at("sphere", (0.0, 0.0, 0.577), "fingertip", scale=SCALE, budget_s=30).attempts


def test_a_template_authored_with_clicks_in_the_browser_passes_templates_check(
    app, chrome, tmp_path: Path
) -> None:
    browser = _open(chrome, app)
    _button(browser, "Template")
    _wait(lambda: app.mode == "Template", 30, "template mode")
    tp = app.template
    _select(browser, "Open template", "fingertip_large")
    _wait(
        lambda: len(tp.state.contacts) == len(app.session.library.get("fingertip_large").contacts),
        10,
        "the template to open",
    )
    original = list(tp.state.contacts)

    # look at the index fingertip from outside the hand, so the centre of the view is on it
    tip = tp.drawing.link_to_world("ff_tip", np.zeros(3))
    (client,) = [c for c in app.server.get_clients().values()][-1:]
    client.camera.position = tuple(tip + np.array([0.0, 0.0, 0.12]))
    client.camera.look_at = tuple(tip)
    time.sleep(1.5)
    _click_canvas(browser)
    _wait(lambda: len(tp.state.contacts) == len(original) + 1, 20, "a contact from the click")
    added = tp.state.contacts[-1]
    assert added.link in app.session.hand.link_names
    subject = f"contact {len(original)} ({added.link})"

    def checked() -> list:
        return [r for r in tp.state.checks if r.check == "contact on its link" and r.subject == subject]

    _wait(checked, 20, "the live checks of the new contact")
    assert checked()[0].ok, checked()

    _button(browser, "Remove last contact")
    _wait(lambda: len(tp.state.contacts) == len(original), 30, "the contact to go")
    out = tmp_path / "fingertip_browser.yaml"
    _type_into(browser, "File", str(out))
    _wait(lambda: str(tp.file_in.value) == str(out), 30, "the file name")
    _button(browser, "Save template")
    _wait(lambda: out.is_file(), 20, "the template file")
    check = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "templates", "check", str(out)],
        capture_output=True,
        text=True,
    )
    assert check.returncode == 0, check.stdout + check.stderr
    from dexonomy_core.templates import load_template

    saved = load_template(out)
    assert [c.link for c in saved.contacts] == [c.link for c in original]


def test_dragging_a_fingertip_target_moves_that_tip_there_by_ik(app) -> None:
    app.set_mode("Template")
    tp = app.template
    tp.template_dd.value = "fingertip_large"
    _wait(
        lambda: len(tp.state.contacts) == len(app.session.library.get("fingertip_large").contacts),
        10,
        "the template",
    )
    tp.ik_cb.value = True
    _wait(lambda: len(tp._targets) == 4, 30, "the fingertip targets")
    tips = {link: tp.drawing.link_to_world(link, np.zeros(3)) for link in tp._targets}
    goal = tips["ff_tip"] + np.array([0.0, 0.0, -0.01])
    before = dict(tp.state.joints)
    tp._targets["ff_tip"].position = tuple(goal)  # what a drag in the page does to the control
    tp._target_moved("ff_tip")
    _wait(lambda: tp.state.joints != before and "IK" in tp.state.message, 30, "the IK")
    tp.worker.submit(lambda: None).result()
    assert np.linalg.norm(tp.drawing.link_to_world("ff_tip", np.zeros(3)) - goal) < 0.002, tp.state.message
    for link in ("mf_tip", "rf_tip", "th_tip"):  # the others hold their targets
        assert np.linalg.norm(tp.drawing.link_to_world(link, np.zeros(3)) - tips[link]) < 0.002
    tp.ik_cb.value = False
    app.set_mode("Grasp")
