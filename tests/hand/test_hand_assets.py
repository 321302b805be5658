"""Downloading a pinned asset folder: loopback HTTP server serving the offline Inspire copy."""

from __future__ import annotations

import functools
import http.server
import re
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

from dexonomy_core.errors import AssetError
from dexonomy_core.hand import load_hand, read_description
from dexonomy_core.hand.assets import SENTINEL, asset_cache_path, resolve_asset, verify_folder
from dexonomy_core.hand.schema import AssetSource, PinnedAsset
from dexonomy_core.paths import bundled_dir

pytestmark = pytest.mark.network

INSPIRE_YAML = bundled_dir("hands") / "inspire" / "hand.yaml"


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:
        pass


@pytest.fixture(scope="module")
def offline_inspire(shared_dir: Path) -> Path:
    folder = shared_dir / "assets" / "dex-urdf" / "inspire_hand"
    if not folder.is_dir():
        pytest.skip("offline Inspire copy absent")
    return folder


@pytest.fixture(scope="module")
def server_url(offline_inspire: Path) -> Iterator[str]:
    handler = functools.partial(_Quiet, directory=str(offline_inspire))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()


def _pinned(url: str) -> PinnedAsset:
    source = read_description(INSPIRE_YAML).model
    assert isinstance(source, AssetSource)
    return source.asset.model_copy(update={"url": url})


def test_offline_copy_matches_pinned_checksums(offline_inspire: Path) -> None:
    asset = _pinned("http://unused")
    assert verify_folder(offline_inspire, asset) == []


def test_download_right_checksums(server_url: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    asset = _pinned(server_url)
    folder = resolve_asset(asset, assets_root="", cache=tmp_path)
    assert folder == asset_cache_path(asset, tmp_path)
    assert (folder / SENTINEL).is_file()
    assert verify_folder(folder, asset) == []
    assert not [p for p in folder.parent.iterdir() if p.name.endswith(".partial")]

    # The downloaded folder is what the loader uses when no offline copy is configured.
    d = yaml.safe_load(INSPIRE_YAML.read_text())
    d["model"]["asset"]["url"] = server_url
    hand_yaml = tmp_path / "inspire.yaml"
    hand_yaml.write_text(yaml.safe_dump(d, sort_keys=False))
    monkeypatch.delenv("DEXONOMY_ASSETS", raising=False)
    monkeypatch.setenv("DEXONOMY_CACHE_DIR", str(tmp_path))
    hand = load_hand(hand_yaml)
    assert hand.source_path.is_relative_to(folder)
    assert hand.model.nq == 19 and hand.model.neq == 6 and hand.model.nu == 6


def test_download_wrong_checksum_leaves_no_cache(server_url: str, tmp_path: Path) -> None:
    asset = _pinned(server_url)
    files = dict(asset.files)
    rel = sorted(files)[-1]
    files[rel] = "0" * 64
    bad = asset.model_copy(update={"files": files})
    with pytest.raises(AssetError) as info:
        resolve_asset(bad, assets_root="", cache=tmp_path)
    message = str(info.value)
    assert "checksum mismatch" in message and rel in message and "\n" not in message
    assets_dir = tmp_path / "assets"
    assert not asset_cache_path(bad, tmp_path).exists()
    assert list(assets_dir.iterdir()) == []  # no half-written staging folder either


def test_unreachable_server_is_a_clear_error(tmp_path: Path) -> None:
    asset = _pinned("http://127.0.0.1:9")  # discard port: connection refused
    with pytest.raises(AssetError, match="could not download"):
        resolve_asset(asset, assets_root="", cache=tmp_path, timeout_s=5)
    assert list((tmp_path / "assets").iterdir()) == []


def test_offline_mode_refuses_to_download(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DEXONOMY_ASSETS_OFFLINE", "1")
    with pytest.raises(AssetError, match="not available offline"):
        resolve_asset(_pinned("http://127.0.0.1:9"), assets_root="", cache=tmp_path)


def test_menagerie_errors_tell_a_bad_entry_from_a_bad_menagerie_root(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from dexonomy_core.hand.assets import resolve_model_file
    from dexonomy_core.hand.schema import MenagerieSource

    with pytest.raises(AssetError, match=r"has no entry 'right_hnd' — valid entries: .*right_hand"):
        resolve_model_file(MenagerieSource(menagerie="wonik_allegro", entry="right_hnd"), tmp_path)
    monkeypatch.setenv("MENAGERIE_ROOT", str(tmp_path))  # set, but no Menagerie there
    with pytest.raises(
        AssetError,
        match=re.escape(f"MENAGERIE_ROOT={tmp_path} must be a Menagerie checkout holding wonik_allegro/"),
    ):
        resolve_model_file(MenagerieSource(menagerie="wonik_allegro", entry="right_hand"), tmp_path)
