"""A contact sheet: labelled tiles of images in a grid (Pillow)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from PIL import Image as PILImage

BACKGROUND = (255, 255, 255)
TITLE_COLOUR = (20, 20, 20)
SUBTITLE_COLOUR = (90, 90, 90)
EMPTY_COLOUR = (236, 236, 236)


@dataclass(frozen=True)
class Tile:
    """One cell of a contact sheet.

    Attributes:
        image: (H, W, 3) uint8 RGB, or None for an empty cell (drawn as a grey box).
        title: first label line (e.g. the grasp type).
        subtitle: second label line (e.g. object and metrics, or why the cell is empty).
    """

    image: np.ndarray | None
    title: str
    subtitle: str = ""


def _font(size: int):
    from PIL import ImageFont

    for name in ("DejaVuSans.ttf", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"):
        try:
            return ImageFont.truetype(name, size)
        except OSError:
            continue
    return ImageFont.load_default()


def _fit(draw, text: str, font, width: int) -> str:
    if draw.textlength(text, font=font) <= width:
        return text
    while text and draw.textlength(text + "…", font=font) > width:
        text = text[:-1]
    return text + "…"


def contact_sheet(
    tiles: list[Tile],
    *,
    columns: int | None = None,
    tile_size: tuple[int, int] = (320, 240),
    title: str = "",
) -> PILImage.Image:
    """Lay tiles out in a grid with two label lines under each.

    Args:
        tiles: the cells, in reading order.
        columns: cells per row (default: about square, at most 6).
        tile_size: (width, height) pixels each image is resized to.
        title: a heading line over the grid ("" for none).

    Returns:
        The sheet as an RGB :class:`PIL.Image.Image`.
    """
    from PIL import Image, ImageDraw

    n = max(len(tiles), 1)
    cols = columns or min(6, max(1, int(np.ceil(np.sqrt(n)))))
    rows = int(np.ceil(n / cols))
    tw, th = tile_size
    pad = 8
    title_font, sub_font = _font(15), _font(12)
    head_font = _font(20)
    label_h = 40
    head_h = 36 if title else 0
    width = cols * (tw + pad) + pad
    if title:
        measure = ImageDraw.Draw(Image.new("RGB", (1, 1)))
        width = max(width, int(np.ceil(measure.textlength(title, font=head_font))) + 2 * pad + 2)
    sheet = Image.new("RGB", (width, head_h + rows * (th + label_h + pad) + pad), BACKGROUND)
    draw = ImageDraw.Draw(sheet)
    if title:
        draw.text(
            (pad, 8), _fit(draw, title, head_font, sheet.width - 2 * pad), fill=TITLE_COLOUR, font=head_font
        )
    for k, tile in enumerate(tiles):
        r, c = divmod(k, cols)
        x = pad + c * (tw + pad)
        y = head_h + pad + r * (th + label_h + pad)
        if tile.image is None:
            draw.rectangle([x, y, x + tw - 1, y + th - 1], fill=EMPTY_COLOUR)
        else:
            img = Image.fromarray(np.asarray(tile.image, np.uint8)).convert("RGB")
            img.thumbnail((tw, th), Image.Resampling.LANCZOS)
            sheet.paste(img, (x + (tw - img.width) // 2, y + (th - img.height) // 2))
        draw.text(
            (x + 2, y + th + 3),
            _fit(draw, tile.title, title_font, tw - 4),
            fill=TITLE_COLOUR,
            font=title_font,
        )
        if tile.subtitle:
            draw.text(
                (x + 2, y + th + 22),
                _fit(draw, tile.subtitle, sub_font, tw - 4),
                fill=SUBTITLE_COLOUR,
                font=sub_font,
            )
    return sheet
