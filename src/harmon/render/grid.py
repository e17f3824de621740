"""Frame selection and the labelled frame grid shown to the vision-language model.

Each frame carries its motion frame index as a red number in its upper-right corner; the grid may
carry a one-line caption (the camera, how the frames were chosen) in a band under the tiles.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from harmon.errors import InputError

LABEL_RGB = (230, 0, 0)
OUTLINE_RGB = (255, 255, 255)
GAP_RGB = (255, 255, 255)
GAP = 4  # [px] white line between tiles
LABEL_HEIGHT = 0.12  # label cap height as a fraction of the tile side
CAPTION_HEIGHT = 0.06  # caption band height as a fraction of the tile side
CAPTION_RGB = (60, 60, 60)


def sample_frame_indices(num_frames: int, n: int) -> list[int]:
    """``n`` frame indices equally spaced over ``num_frames`` frames, first and last included.

    ``n == 1`` gives ``[0]``; with fewer frames than ``n`` some indices repeat.
    """
    if num_frames < 1:
        raise InputError("motion", "has no frames")
    if n < 1:
        raise InputError("frames", f"need at least one frame, got {n}")
    if n == 1:
        return [0]
    return [int(round(k * (num_frames - 1) / (n - 1))) for k in range(n)]


def grid_layout(n: int) -> tuple[int, int]:
    """(rows, cols) of a grid of ``n`` tiles: as square as possible, filled row by row."""
    if n < 1:
        raise InputError("frames", f"need at least one frame, got {n}")
    cols = math.ceil(math.sqrt(n))
    return math.ceil(n / cols), cols


@lru_cache(maxsize=16)
def _font(px: int) -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    return ImageFont.load_default(size=px)  # Pillow's bundled font, scalable since Pillow 10.1


def _label_layout(width: int, height: int, text: str):
    """Font, outline width, text origin and box (left, top, right, bottom) [px] of a label."""
    side = min(width, height)
    font = _font(max(10, round(side * LABEL_HEIGHT / 0.72)))
    stroke = max(1, side // 160)
    left, top, right, bottom = font.getbbox(text, stroke_width=stroke)
    pad = max(2, side // 60)
    origin = (width - pad - right, pad - top)
    box = (width - pad - (right - left), pad, width - pad, pad + (bottom - top))
    return font, stroke, origin, box


def label_box(width: int, height: int, text: str) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) [px] where :func:`label_frame` draws ``text`` on a tile."""
    return _label_layout(width, height, text)[3]


def label_frame(image: np.ndarray, text: str) -> np.ndarray:
    """Copy of ``image`` (H, W, 3) uint8 with ``text`` in red, white-outlined, in its upper-right corner."""
    tile = Image.fromarray(np.ascontiguousarray(image[..., :3]))
    font, stroke, origin, _ = _label_layout(tile.width, tile.height, text)
    ImageDraw.Draw(tile).text(origin, text, fill=LABEL_RGB, font=font, stroke_width=stroke, stroke_fill=OUTLINE_RGB)
    return np.asarray(tile)


def make_grid(
    images: list[np.ndarray], labels: list[str] | None = None, gap: int = GAP, caption: str | None = None
) -> np.ndarray:
    """Tiles ``images`` (each (H, W, 3) uint8, same size) row by row, labelling each with ``labels``;
    a ``caption`` goes in a white band under the tiles."""
    if not images:
        raise InputError("frames", "no images to put in a grid")
    h, w = images[0].shape[:2]
    if any(im.shape[:2] != (h, w) for im in images):
        raise InputError("frames", "grid images must all have the same size")
    if labels is not None and len(labels) != len(images):
        raise InputError("labels", f"{len(labels)} labels for {len(images)} images")
    rows, cols = grid_layout(len(images))
    grid = np.empty((rows * h + (rows - 1) * gap, cols * w + (cols - 1) * gap, 3), np.uint8)
    grid[:] = GAP_RGB
    for k, im in enumerate(images):
        r, c = divmod(k, cols)
        tile = label_frame(im, labels[k]) if labels is not None else im[..., :3]
        grid[r * (h + gap) : r * (h + gap) + h, c * (w + gap) : c * (w + gap) + w] = tile
    return add_caption(grid, caption, min(h, w)) if caption else grid


def caption_height(tile_side: int, lines: int = 1) -> int:
    """[px] height of a caption band of ``lines`` lines under a grid of tiles of side ``tile_side``."""
    return lines * max(12, round(tile_side * CAPTION_HEIGHT))


def _caption_lines(text: str, width: int, line: int) -> tuple[ImageFont.ImageFont | ImageFont.FreeTypeFont, list[str]]:
    """The font and the lines of ``text`` that fit ``width`` [px]: shrunk down to 9 px, then wrapped."""
    px = max(9, round(line * 0.72))
    while px > 9 and _font(px).getlength(text) > width:
        px -= 1
    font = _font(px)
    lines: list[str] = []
    for word in text.split():
        if lines and font.getlength(f"{lines[-1]} {word}") <= width:
            lines[-1] += f" {word}"
        else:
            lines.append(word)
    return font, lines or [""]


def add_caption(grid: np.ndarray, text: str, tile_side: int) -> np.ndarray:
    """``grid`` (H, W, 3) with a white band below holding ``text`` in dark grey (wrapped to fit)."""
    line = caption_height(tile_side)
    font, lines = _caption_lines(text, grid.shape[1] - 2 * GAP, line)
    out = np.empty((grid.shape[0] + line * len(lines), grid.shape[1], 3), np.uint8)
    out[:] = GAP_RGB
    out[: grid.shape[0]] = grid
    image = Image.fromarray(out)
    draw = ImageDraw.Draw(image)
    for k, words in enumerate(lines):
        top = font.getbbox(words)[1]
        size = font.size if isinstance(font, ImageFont.FreeTypeFont) else line // 2
        draw.text((GAP, grid.shape[0] + k * line + (line - size) // 2 - top // 2), words, fill=CAPTION_RGB, font=font)
    return np.asarray(image)


def tile_origin(k: int, n: int, tile: tuple[int, int], gap: int = GAP) -> tuple[int, int]:
    """(row, col) [px] of the upper-left corner of tile ``k`` of ``n`` with ``tile`` = (H, W)."""
    _, cols = grid_layout(n)
    r, c = divmod(k, cols)
    return r * (tile[0] + gap), c * (tile[1] + gap)


def save_png(image: np.ndarray, path: Path) -> Path:
    Image.fromarray(image).save(path, optimize=False, compress_level=3)
    return path
