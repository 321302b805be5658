"""Offscreen rendering with real MuJoCo, real hands and a real synthesis run: PNG sizes, the hand
is visible (not a blank image, its pixels differ from the background), contacts are drawn, the
best grasp per type and the contact sheet. Skips cleanly where no EGL / OSMesa loads."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from dexonomy_core.render import (
    RenderStyle,
    Tile,
    best_rows,
    contact_sheet,
    render_available,
    render_hand,
    render_template,
    template_markers,
)

SMALL = RenderStyle(width=320, height=240, shadows=False)


@pytest.fixture(scope="module", autouse=True)
def _gl() -> None:
    ok, reason = render_available()
    if not ok:
        pytest.skip(f"offscreen rendering unavailable: {reason}")


def _png(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as img:
        assert img.mode == "RGB"
        return np.asarray(img)


def _red_pixels(img: np.ndarray) -> int:
    r, g, b = (img[..., k].astype(int) for k in range(3))
    return int(((r > 150) & (g < 70) & (b < 70)).sum())


def _assert_hand_visible(img: np.ndarray, background: np.ndarray, min_fraction: float = 0.05) -> None:
    assert img.std() > 10, "a blank image"
    differs = np.abs(img.astype(int) - background.astype(int)).max(axis=-1) > 12
    assert differs.mean() > min_fraction, f"the hand covers only {differs.mean():.1%} of the image"


def _app():
    from dexonomy_core.cli import render as render_cli
    from dexonomy_core.cli.app import app, build_app

    build_app()
    render_cli.register(app)  # idempotent: a no-op once the lead lists "render" in the core modules
    return app


@pytest.fixture(scope="module")
def allegro():
    from dexonomy_core.hand import load_hand

    return load_hand("allegro")


def test_template_render_shows_the_hand_and_its_contacts(allegro) -> None:
    from dexonomy_core.templates import TemplateLibrary

    template = TemplateLibrary(allegro).get("fingertip_large")
    img = render_template(allegro, template, SMALL)
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    background = render_hand(allegro, dict(template.joints), style=SMALL, show_hand=False)
    assert background.std() < img.std(), "the background alone is plainer than the hand"
    _assert_hand_visible(img, background)
    bare = render_hand(allegro, dict(template.joints), style=SMALL)
    assert _red_pixels(img) > 20 * len(template.contacts), "every contact is a visible red sphere"
    assert _red_pixels(bare) < _red_pixels(img) / 10, "the hand itself is grey, not red"


@pytest.mark.parametrize("name", ["allegro", "shadow", "inspire"])
def test_every_hand_renders_on_a_light_background(name: str) -> None:
    from dexonomy_core.hand import load_hand

    hand = load_hand(name)
    img = render_hand(hand, {}, style=SMALL)
    background = render_hand(hand, {}, style=SMALL, show_hand=False)
    assert background.min() > 150, "the sky gradient is drawn (no black background)"
    _assert_hand_visible(img, background)
    grey = img[np.abs(img.astype(int) - background.astype(int)).max(axis=-1) > 12]
    assert np.ptp(grey.mean(axis=0)) < 25, "the hand is drawn grey"


def test_the_pose_changes_the_image(allegro) -> None:
    from dexonomy_core.templates import TemplateLibrary

    lib = TemplateLibrary(allegro)
    a = render_template(allegro, lib.get("fingertip_large"), SMALL)
    b = render_template(allegro, lib.get("fingertip_wide"), SMALL)
    c = render_template(allegro, lib.get("fingertip_large"), SMALL)
    assert np.array_equal(a, c), "rendering is deterministic"
    assert np.abs(a.astype(int) - b.astype(int)).max(axis=-1).astype(bool).mean() > 0.01


def test_templates_render_cli_writes_one_png_per_template(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from dexonomy_core.hand import load_hand
    from dexonomy_core.templates import TemplateLibrary

    out = tmp_path / "renders"
    args = ["templates", "render", "fingertip", "--hand", "allegro", "--out", str(out)]
    result = CliRunner().invoke(_app(), [*args, "--width", "200", "--height", "150", "--no-shadows"])
    assert result.exit_code == 0, result.output
    expected = {f"allegro_{t.name}.png" for t in TemplateLibrary(load_hand("allegro")).resolve("fingertip")}
    assert {p.name for p in out.glob("*.png")} == expected | {"allegro_templates.png"}
    for p in out.glob("allegro_fingertip_*.png"):
        img = _png(p)
        assert img.shape == (150, 200, 3) and img.std() > 10


def test_templates_render_takes_a_template_file_outside_the_library(tmp_path: Path) -> None:
    """What an author renders right after `templates new`: the file names its hand."""
    import shutil

    from typer.testing import CliRunner

    src = Path(__file__).resolve().parents[2] / "taxonomy/templates/allegro/fingertip_wide.yaml"
    mine = tmp_path / "fingertip_mine.yaml"
    shutil.copy(src, mine)
    out = tmp_path / "renders"
    result = CliRunner().invoke(
        _app(), ["templates", "render", str(mine), "--out", str(out), "--width", "200", "--height", "150"]
    )
    assert result.exit_code == 0, result.output
    assert [p.name for p in out.glob("*.png")] == ["allegro_fingertip_mine.png"]
    ref = tmp_path / "ref"
    CliRunner().invoke(
        _app(),
        [
            "templates",
            "render",
            "fingertip_wide",
            "--hand",
            "allegro",
            "--out",
            str(ref),
            "--width",
            "200",
            "--height",
            "150",
        ],
    )
    assert np.array_equal(_png(out / "allegro_fingertip_mine.png"), _png(ref / "allegro_fingertip_wide.png"))


def test_template_markers_follow_the_template(allegro) -> None:
    from dexonomy_core.templates import TemplateLibrary

    template = TemplateLibrary(allegro).get("fingertip_narrow")
    markers = template_markers(template)
    assert [m.link for m in markers] == [c.link for c in template.contacts]
    assert np.allclose(markers[0].normal_link, template.contacts[0].normal)


def test_contact_sheet_lays_out_labelled_tiles() -> None:
    img = np.zeros((120, 160, 3), np.uint8)
    img[:] = (40, 160, 90)
    sheet = contact_sheet(
        [Tile(img, "1_large_diameter", "mug"), Tile(None, "2_small_diameter", "no validated grasp")],
        columns=2,
        tile_size=(160, 120),
        title="shadow",
    )
    arr = np.asarray(sheet)
    assert sheet.width >= 2 * 160 and sheet.height > 120
    assert (arr == (40, 160, 90)).all(axis=-1).sum() == 160 * 120, "the image is pasted unscaled when it fits"
    assert (arr < 128).all(axis=-1).sum() > 300, "labels are drawn"
    assert (arr == (236, 236, 236)).all(axis=-1).sum() >= 160 * 120 - 200, "an empty cell is a grey box"


# ------------------------------------------------------------------------------ a real run


@pytest.fixture(scope="module")
def sphere_run(tmp_path_factory: pytest.TempPathFactory, demo_objects: Path) -> Path:
    """A 2-attempt Allegro fingertip synthesis on the sphere of the session's prepared
    primitives (``demo_objects``: a trimesh icosphere and cylinder through the real pipeline)."""
    from dexonomy_core.synth import SynthConfig, synthesize

    root = tmp_path_factory.mktemp("render_run")
    run = root / "run"
    summary = synthesize(
        SynthConfig(
            hand="allegro",
            types="fingertip",
            objects_dir=str(demo_objects),
            objects=["sphere"],
            out=str(run),
            scales=[0.04],
            attempts=2,
            epochs=1,
            jobs=1,
            seed=0,
            sinks=[],
        )
    )
    assert summary["successes"] >= 1, "a fingertip grasp of a sphere validates"
    return run


def test_best_row_is_a_success_with_the_lowest_penetration(sphere_run: Path) -> None:
    from dexonomy_core.dataset import load_run

    ds = load_run(sphere_run)
    best = best_rows(ds)
    assert set(best) == {"fingertip"}
    cols = ds.columns
    row = best["fingertip"]
    assert cols["success"][row]
    names = [str(n) for n in cols["metric_names"]]
    pd = cols["metrics"][:, names.index("pd_mm")]
    assert pd[row] <= pd[cols["success"]].min() + 0.5
    assert best_rows(ds, ["1_large_diameter"]) == {}


def test_render_run_cli_writes_type_pngs_and_a_contact_sheet(sphere_run: Path, tmp_path: Path) -> None:
    import time

    from typer.testing import CliRunner

    from dexonomy_core.dataset import load_run
    from dexonomy_core.hand import load_hand
    from dexonomy_core.render import render_grasp

    out = tmp_path / "gallery"
    started = time.perf_counter()
    result = CliRunner().invoke(_app(), ["render", str(sphere_run), "--out", str(out), "--no-shadows"])
    assert result.exit_code == 0, result.output
    assert time.perf_counter() - started < 30
    img = _png(out / "fingertip.png")
    assert img.shape == (480, 640, 3)
    assert _red_pixels(img) > 20, "the grasp's contacts are drawn"
    sheet = _png(out / "contact_sheet.png")
    assert sheet.shape[0] > 240 and sheet.shape[1] >= 320

    # the hand is visible against the background and the object alone
    ds = load_run(sphere_run)
    grasp = ds.grasps([best_rows(ds)["fingertip"]])[0]
    objects = json.loads((sphere_run / "config.json").read_text())["synth"]["objects_dir"]
    hand = load_hand("allegro")
    style = RenderStyle(shadows=False)
    assert np.array_equal(render_grasp(hand, grasp, objects, style), img)
    from dexonomy_core.objects.folder import load_prepared_object
    from dexonomy_core.render import SceneObject

    v, f = load_prepared_object(Path(objects) / grasp.object_id).query_surface()
    obj = SceneObject(v, f, grasp.object_scale, grasp.T_world_obj)
    joints = dict(zip(grasp.joint_names, grasp.grasp.qpos, strict=True))
    no_hand = render_hand(
        hand, joints, root_pose=grasp.grasp.root_pose, obj=obj, style=style, show_hand=False
    )
    _assert_hand_visible(img, no_hand)
    blue = (img[..., 2].astype(int) - img[..., 0].astype(int)) > 60
    assert blue.mean() > 0.01, "the object is drawn in its own colour"


def test_render_errors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from dexonomy_core.cli.app import main

    _app()
    with pytest.raises(SystemExit) as exc:
        main(["render", str(tmp_path), "--out", str(tmp_path / "g")])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no config.json" in err


def test_unknown_type_in_the_run_lists_its_types(sphere_run: Path, tmp_path: Path) -> None:
    from dexonomy_core.errors import ConfigError
    from dexonomy_core.render import render_run

    with pytest.raises(ConfigError, match="its types: fingertip"):
        render_run(sphere_run, tmp_path / "g", types="17")
