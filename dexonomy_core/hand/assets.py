"""Resolving a hand's model file: Menagerie, a pinned (downloaded, verified) folder, or a path.

Pinned asset folders (``model: {asset: ...}`` in a hand.yaml) are resolved like
``mujoco-menagerie`` resolves its models:

1. ``$DEXONOMY_ASSETS/<folder>`` when that folder exists (an offline copy);
2. the user cache ``cache_dir()/assets/<folder>-<commit[:12]>/`` when its ``.complete``
   sentinel exists;
3. otherwise every listed file is downloaded from ``<url>/<relative path>`` into a staging
   folder beside the cache entry, checked against its sha256, and the folder is published with
   one ``os.replace``. Any failure removes the staging folder, so the cache never holds a
   half-written or unverified folder.

``DEXONOMY_ASSETS_OFFLINE=1`` forbids downloading (step 3 raises instead), for Menagerie
models too (they then come from ``MENAGERIE_ROOT`` or mujoco-menagerie's cache).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import urllib.error
import urllib.request
import uuid
from pathlib import Path

from dexonomy_core.errors import AssetError
from dexonomy_core.hand.schema import AssetSource, FileSource, MenagerieSource, ModelSource, PinnedAsset
from dexonomy_core.paths import cache_dir

ASSETS_ENV = "DEXONOMY_ASSETS"
OFFLINE_ENV = "DEXONOMY_ASSETS_OFFLINE"
SENTINEL = ".complete"
_CHUNK = 1 << 20


def sha256_file(path: Path) -> str:
    """Hex sha256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(_CHUNK):
            h.update(chunk)
    return h.hexdigest()


def asset_cache_path(asset: PinnedAsset, cache: Path | None = None) -> Path:
    """Where the pinned folder lives once published in the cache (may not exist yet)."""
    root = Path(cache) if cache is not None else cache_dir()
    safe = asset.folder.strip("/").replace("/", "__")
    return root / "assets" / f"{safe}-{asset.commit[:12]}"


def resolve_asset(
    asset: PinnedAsset,
    *,
    assets_root: Path | str | None = None,
    cache: Path | None = None,
    timeout_s: float = 60.0,
) -> Path:
    """The local folder holding ``asset``, downloading and verifying it first if needed.

    Args:
        asset: the pinned folder description.
        assets_root: offline asset root (default ``$DEXONOMY_ASSETS``).
        cache: cache root (default :func:`dexonomy_core.paths.cache_dir`).
        timeout_s: per-request network timeout, seconds.

    Returns:
        The folder; ``folder / asset.file`` is the model file.

    Raises:
        AssetError: not available offline and the download failed or a checksum differs.
    """
    root = assets_root if assets_root is not None else os.environ.get(ASSETS_ENV)
    if root:
        local = Path(root) / asset.folder
        if (local / asset.file).is_file():
            return local
    target = asset_cache_path(asset, cache)
    if (target / SENTINEL).is_file():
        return target
    if os.environ.get(OFFLINE_ENV, "") not in ("", "0"):
        raise AssetError(
            f"asset {asset.folder!r} (commit {asset.commit}) is not available offline",
            f"set {ASSETS_ENV} to a folder containing {asset.folder}/ or unset {OFFLINE_ENV} to download it",
        )
    download_asset(asset, target, timeout_s=timeout_s)
    return target


def download_asset(asset: PinnedAsset, target: Path, *, timeout_s: float = 60.0) -> None:
    """Download every file of ``asset`` into ``target``, verified, published atomically.

    Raises:
        AssetError: a request failed or a file's sha256 differs from the description's.
    """
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = target.parent / f".{target.name}.{uuid.uuid4().hex[:8]}.partial"
    base = asset.url.rstrip("/")
    try:
        for rel, expected in sorted(asset.files.items()):
            dest = staging / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            url = f"{base}/{rel}"
            try:
                with urllib.request.urlopen(url, timeout=timeout_s) as resp, open(dest, "wb") as out:
                    shutil.copyfileobj(resp, out, _CHUNK)
            except (urllib.error.URLError, OSError, ValueError) as exc:
                raise AssetError(
                    f"could not download {url} for asset {asset.folder!r}: {exc}",
                    f"check the network, or put an offline copy under ${ASSETS_ENV}/{asset.folder}",
                ) from exc
            got = sha256_file(dest)
            if got != expected.lower():
                raise AssetError(
                    f"checksum mismatch for {url}: sha256 {got}, the hand description pins {expected}",
                    "the upstream file changed or the download was corrupted; nothing was cached —"
                    " retry, or fix the pinned commit/checksums in the hand.yaml",
                )
        (staging / SENTINEL).write_text(f"{asset.url}\n{asset.commit}\n")
        try:
            os.replace(staging, target)
        except OSError:
            # Another process published it first: keep theirs if it is complete.
            if not (target / SENTINEL).is_file():
                raise
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)


def verify_folder(folder: Path, asset: PinnedAsset) -> list[str]:
    """Relative paths of ``asset.files`` that are missing or differ in ``folder`` (empty = ok)."""
    bad = []
    for rel, expected in sorted(asset.files.items()):
        path = folder / rel
        if not path.is_file() or sha256_file(path) != expected.lower():
            bad.append(rel)
    return bad


def resolve_model_file(source: ModelSource, base_dir: Path) -> Path:
    """The MJCF / URDF file of a model source.

    Args:
        source: the description's ``model``.
        base_dir: folder of the hand.yaml (relative ``file:`` paths are relative to it).

    Raises:
        AssetError: the model file cannot be found or fetched.
    """
    if isinstance(source, FileSource):
        path = Path(source.file).expanduser()
        return path if path.is_absolute() else (base_dir / path).resolve()
    if isinstance(source, AssetSource):
        return resolve_asset(source.asset) / source.asset.file
    if isinstance(source, MenagerieSource):
        return _menagerie_xml(source)
    raise AssetError(f"unsupported model source {source!r}", "use menagerie, asset or file")


def _menagerie_xml(source: MenagerieSource) -> Path:
    import mujoco_menagerie

    try:
        robot = mujoco_menagerie.get(source.menagerie)
    except Exception as exc:
        raise AssetError(
            f"Menagerie has no robot {source.menagerie!r} ({exc})",
            "use a name from mujoco_menagerie.names() (e.g. shadow_hand, wonik_allegro, leap_hand)",
        ) from exc
    offline = os.environ.get(OFFLINE_ENV, "") not in ("", "0")
    if offline and not os.environ.get("MENAGERIE_ROOT") and not mujoco_menagerie.Cache().is_cached(robot):
        raise AssetError(
            f"Menagerie {source.menagerie!r} is not available offline ({OFFLINE_ENV} is set)",
            f"set MENAGERIE_ROOT to a Menagerie checkout holding {source.menagerie}/ or unset {OFFLINE_ENV}",
        )
    try:
        return Path(robot.xml(source.entry))
    except Exception as exc:
        names = list(getattr(robot, "entry_names", []) or [])
        if names and source.entry not in names:
            raise AssetError(
                f"Menagerie {source.menagerie!r} has no entry {source.entry!r}",
                f"valid entries: {', '.join(names)}",
            ) from exc
        root = os.environ.get("MENAGERIE_ROOT")
        fix = (
            f"MENAGERIE_ROOT={root} must be a Menagerie checkout holding {source.menagerie}/: fix or unset it"
            if root
            else f"this needs the network once (then it is cached); offline, set MENAGERIE_ROOT to a "
            f"Menagerie checkout holding {source.menagerie}/"
        )
        raise AssetError(
            f"could not get the model of Menagerie {source.menagerie!r} ({source.entry}): {exc}", fix
        ) from exc
