"""`dexonomy report`: the page and its figures, opened in a real browser (headless Chromium)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory, demo_objects: Path) -> Path:
    from dexonomy_core.build import BuildPlan, build

    out = tmp_path_factory.mktemp("report") / "ds"
    plan = BuildPlan(
        hands=["allegro"], types=["fingertip"], objects=[str(demo_objects)], scales=[0.04, 0.05], attempts=3
    )
    build(plan, out)
    return out


def test_every_figure_of_the_page_loads_and_is_not_blank_in_chromium(
    build_dir: Path, tmp_path: Path, chrome
) -> None:
    from PIL import Image

    out = tmp_path / "report"
    done = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "report", str(build_dir), "--out", str(out), "--no-contact-sheet"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    browser = chrome(1200, 3000)
    browser.get((out / "index.html").as_uri())
    images = browser.find_elements("tag name", "img")
    assert len(images) == 4
    for img in images:
        loaded = browser.execute_script("return arguments[0].complete && arguments[0].naturalWidth", img)
        assert loaded and loaded > 100, img.get_attribute("src")
        shot = tmp_path / "shot.png"
        img.screenshot(str(shot))
        pixels = np.asarray(Image.open(shot).convert("L"), dtype=float)
        assert pixels.std() > 5, f"{img.get_attribute('alt')} looks blank"
    assert "successes" in browser.find_element("tag name", "table").text


def test_a_folder_that_is_not_a_run_is_one_clear_error(tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "dexonomy_core", "report", str(tmp_path), "--out", str(tmp_path / "r")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert (
        done.returncode != 0 and "not a run or build folder" in done.stderr and "Traceback" not in done.stderr
    )
