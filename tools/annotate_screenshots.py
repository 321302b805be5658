"""Screenshots of ``dexonomy annotate`` (grasp mode and template mode) for docs/gallery/.

    python tools/annotate_screenshots.py --objects out/objects/ycb [--hand shadow]
        [--object 006_mustard_bottle] [--type 11] [--scale 0.08] [--template 14_tripod] [--out docs/gallery]

Serves the app on 127.0.0.1, opens it in headless Chromium (Debian's chromium + chromedriver),
asks for grasps at a point on the object's front (the ray the camera's centre casts) and takes
the page once a grasp is shown; then opens a template in template mode and takes the page again.
"""

from __future__ import annotations

import argparse
import shutil
import socket
import time
from pathlib import Path

import numpy as np


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--objects", required=True)
    ap.add_argument("--hand", default="shadow")
    ap.add_argument("--object", default="006_mustard_bottle")
    ap.add_argument("--type", default="11")
    ap.add_argument("--scale", type=float, default=0.08)
    ap.add_argument("--template", default="14_tripod")
    ap.add_argument("--out", default="docs/gallery")
    ap.add_argument("--tries", type=int, default=6, help="clicks (points around the front) before giving up")
    args = ap.parse_args()

    from dexonomy_plugins.annotate.app import AnnotateApp
    from dexonomy_plugins.annotate.grasp_panel import type_label
    from selenium import webdriver

    from dexonomy_core.taxonomy import resolve_grasp_type

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "chromium"
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--window-size=1400,860",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
    ):
        options.add_argument(flag)
    with AnnotateApp(
        args.hand, args.objects, out_dir="/tmp/dexonomy_annotate_screens", port=_port(), budget_s=20
    ) as app:
        browser = webdriver.Chrome(
            options=options, service=webdriver.ChromeService(shutil.which("chromedriver"))
        )
        try:
            browser.get(app.url)
            while not app.server.get_clients():
                time.sleep(0.2)
            g = app.grasp
            g.object_dd.value = args.object
            g.scale_in.value = args.scale
            g.type_dd.value = type_label(resolve_grasp_type(args.type))
            time.sleep(3.0)
            (client,) = list(app.server.get_clients().values())[-1:]
            g.focus_camera(client)
            rng = np.random.default_rng(0)
            for k in range(args.tries):
                d = 3.0 * args.scale
                origin = np.array([d, -d, 0.6 * d])
                target = rng.normal(0.0, 0.25 * args.scale, 3) if k else np.zeros(3)
                future = g.on_click(origin, target - origin)
                if future is not None:
                    future.result()
                if g.state.grasps:
                    break
            time.sleep(3.0)
            for close in browser.find_elements("css selector", ".mantine-Notification-closeButton"):
                close.click()  # the "software WebGL" notice of a headless browser
            time.sleep(1.0)
            browser.save_screenshot(str(out / "annotate_grasp.png"))
            print(f"grasp mode: {g.state.message}")
            app.set_mode("Template")
            app.template.template_dd.value = args.template
            time.sleep(2.0)
            app.template.focus_camera(client)
            time.sleep(3.0)
            browser.save_screenshot(str(out / "annotate_template.png"))
            print(
                f"template mode: {app.template.checks_md.content.splitlines()[0] if app.template.checks_md.content else ''}"
            )
        finally:
            browser.quit()


if __name__ == "__main__":
    main()
