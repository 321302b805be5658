"""Shared test set-up.

Offline asset roots: where ``../shared`` exists beside the checkout (the developers' machines
and CI), point ``MENAGERIE_ROOT`` and ``DEXONOMY_ASSETS`` at it unless already set. Tests that
need the YCB scans use the ``ycb_dir`` fixture, which skips cleanly when they are absent.

Hand models: at the start the session checks that the bundled hands' model files can be had
(local roots, the cache, or one download). If not, it says so once, forbids further downloads,
and every test that then fails for want of a hand model is reported as skipped with that one
reason (naming ``MENAGERIE_ROOT`` / ``DEXONOMY_ASSETS``) instead of erroring.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
SHARED = REPO_ROOT.parent / "shared"

if (SHARED / "menagerie").is_dir():
    os.environ.setdefault("MENAGERIE_ROOT", str(SHARED / "menagerie"))
if (SHARED / "assets").is_dir():
    os.environ.setdefault("DEXONOMY_ASSETS", str(SHARED / "assets"))
os.environ.setdefault("WARP_CACHE_PATH", str(Path.home() / ".cache" / "dexonomy-warp-tests"))


HAND_MODELS_MISSING: str | None = None
"""Why the hand models cannot be had on this machine (None: they can)."""


def _probe_hand_models() -> str | None:
    from dexonomy_core.errors import DexonomyError
    from dexonomy_core.hand.assets import resolve_model_file
    from dexonomy_core.hand.loader import read_description, resolve_hand_path

    for name in ("allegro", "shadow", "inspire"):
        path = resolve_hand_path(name)
        try:
            model = resolve_model_file(read_description(path).model, path.parent)
        except DexonomyError as exc:
            return f"{name}: {exc.what}"
        if not model.is_file():
            return f"{name}: {model} does not exist"
    return None


def _skip_reason(detail: str) -> str:
    return (
        f"hand models unavailable ({detail}); set MENAGERIE_ROOT to a MuJoCo Menagerie checkout"
        " and DEXONOMY_ASSETS to an asset root (README), or allow the one-time download"
    )


def pytest_sessionstart(session: pytest.Session) -> None:
    global HAND_MODELS_MISSING
    detail = _probe_hand_models()
    if detail is not None:
        HAND_MODELS_MISSING = _skip_reason(detail)
        os.environ["DEXONOMY_ASSETS_OFFLINE"] = "1"  # fail fast from here on


def pytest_report_header(config: pytest.Config) -> str | None:
    return f"dexonomy: {HAND_MODELS_MISSING}" if HAND_MODELS_MISSING else None


def _caused_by_missing_model(excinfo: pytest.ExceptionInfo[BaseException]) -> bool:
    from dexonomy_core.errors import AssetError

    exc: BaseException | None = excinfo.value
    while exc is not None:
        if isinstance(exc, AssetError):
            return True
        text = str(exc)
        if "MENAGERIE_ROOT" in text or "DEXONOMY_ASSETS" in text:
            return True
        exc = exc.__cause__ or exc.__context__
    return False


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]):
    outcome = yield
    report = outcome.get_result()
    missing = HAND_MODELS_MISSING and report.failed and call.excinfo is not None
    if missing and _caused_by_missing_model(call.excinfo):
        report.outcome = "skipped"
        report.longrepr = (str(item.path), item.location[1] or 0, f"Skipped: {HAND_MODELS_MISSING}")


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False, help="also run tests marked slow")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if config.getoption("--runslow") or "slow" in (config.getoption("-m") or ""):
        return
    skip_slow = pytest.mark.skip(reason="slow: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip_slow)


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    if not SHARED.is_dir():
        pytest.skip("../shared is not present on this machine")
    return SHARED


@pytest.fixture(scope="session")
def ycb_dir(shared_dir: Path) -> Path:
    path = shared_dir / "objects" / "ycb"
    if not path.is_dir():
        pytest.skip("../shared/objects/ycb is not present")
    return path


@pytest.fixture(scope="session")
def demo_objects(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A sphere and a cylinder prepared with the real pipeline (shared by the synth tests)."""
    import trimesh

    from dexonomy_core.objects.batch import prepare_batch

    root = tmp_path_factory.mktemp("synth_objects")
    src = root / "src"
    src.mkdir()
    trimesh.creation.icosphere(subdivisions=3, radius=0.04).export(src / "sphere.obj")
    trimesh.creation.cylinder(radius=0.03, height=0.1, sections=48).export(src / "cylinder.obj")
    out = root / "objects"
    result = prepare_batch([src], out, jobs=1, in_process=True)
    assert all(r.get("status") in ("ok", "cached") for r in result.records), result.records
    return out


@pytest.fixture(scope="session")
def shadow_tendon(tmp_path_factory: pytest.TempPathFactory):
    """The bundled Shadow hand, actuated as Menagerie's: J1+J2 of each finger on one tendon
    actuator (18 actuators for 22 joints), the fewer-actuators-than-joints paths on a real model."""
    from dexonomy_core.hand import load_hand

    return load_hand("shadow")


@pytest.fixture
def small_disk(tmp_path: Path):
    """A 64 KiB tmpfs (needs root and mount; skipped otherwise), grown by calling it with a size."""
    mnt = tmp_path / "small"
    mnt.mkdir()
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)], capture_output=True)
    if res.returncode:
        pytest.skip(f"cannot mount a tmpfs here: {res.stderr.decode().strip()}")

    def grow(size: str) -> None:
        subprocess.run(["mount", "-o", f"remount,size={size}", str(mnt)], check=True)

    try:
        yield mnt, grow
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


@pytest.fixture
def chrome():
    """A headless Chromium (Debian's chromium + chromedriver) driven by selenium, with software
    WebGL; skipped with one reason where either is missing. Call it with a window size."""
    import shutil

    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver")
    if not browser or not driver:
        pytest.skip(
            "no chromium + chromedriver on this machine (Debian: apt-get install chromium chromium-driver)"
        )
    webdriver = pytest.importorskip("selenium.webdriver")
    started = []

    def start(width: int = 1280, height: int = 800):
        options = webdriver.ChromeOptions()
        options.binary_location = browser
        for flag in (
            "--headless=new", "--no-sandbox", "--disable-dev-shm-usage", f"--window-size={width},{height}",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
        ):  # fmt: skip
            options.add_argument(flag)
        started.append(
            webdriver.Chrome(options=options, service=webdriver.ChromeService(executable_path=driver))
        )
        return started[-1]

    yield start
    for c in started:
        c.quit()
