"""Frames are chosen equally spaced and shown in a grid, each with its index in red in the upper right."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.render.grid import GAP, grid_layout, label_box, label_frame, make_grid, sample_frame_indices, tile_origin


@pytest.mark.parametrize(
    ("num_frames", "n", "expected"),
    [(120, 4, [0, 40, 79, 119]), (10, 2, [0, 9]), (5, 1, [0]), (3, 5, [0, 0, 1, 2, 2]), (1, 4, [0, 0, 0, 0])],
)
def test_frame_indices_are_equally_spaced_first_and_last_included(num_frames, n, expected):
    assert sample_frame_indices(num_frames, n) == expected


def test_zero_frames_is_an_input_error():
    with pytest.raises(InputError, match="at least one"):
        sample_frame_indices(100, 0)


@pytest.mark.parametrize(
    ("n", "layout"), [(1, (1, 1)), (2, (1, 2)), (3, (2, 2)), (4, (2, 2)), (6, (2, 3)), (9, (3, 3))]
)
def test_grid_is_as_square_as_possible(n, layout):
    assert grid_layout(n) == layout


def _red(image: np.ndarray) -> np.ndarray:
    r, g, b = (image[..., k].astype(int) for k in range(3))
    return (r > 150) & (g < 90) & (b < 90)


@pytest.mark.parametrize("n", [4, 9])
def test_grid_has_n_tiles_each_labelled_in_red_upper_right(n):
    size = 160
    tiles = [np.full((size, size, 3), 40 + 20 * k, np.uint8) for k in range(n)]
    labels = [str(7 * k) for k in range(n)]
    grid = make_grid(tiles, labels)
    rows, cols = grid_layout(n)
    assert grid.shape == (rows * size + (rows - 1) * GAP, cols * size + (cols - 1) * GAP, 3)
    red = _red(grid)
    for k in range(n):
        top, left = tile_origin(k, n, (size, size))
        tile_red = red[top : top + size, left : left + size]
        assert tile_red.sum() > 30, f"tile {k} has no red label"
        ys, xs = np.nonzero(tile_red)
        assert ys.max() < size * 0.25 and xs.min() > size * 0.5  # upper-right corner
        assert np.array_equal(grid[top + size - 1, left], tiles[k][0, 0])  # the picture itself is kept


def test_labels_are_big_enough_to_read():
    size = 480
    image = label_frame(np.full((size, size, 3), 128, np.uint8), "123")
    ys, xs = np.nonzero(_red(image))
    assert np.ptp(ys) >= 0.08 * size  # digits at least ~38 px tall on a 480 px frame
    left, top, right, bottom = label_box(size, size, "123")
    assert left <= xs.min() and xs.max() <= right and top <= ys.min() and ys.max() <= bottom


def test_images_of_different_sizes_are_refused():
    with pytest.raises(InputError, match="same size"):
        make_grid([np.zeros((10, 10, 3), np.uint8), np.zeros((12, 10, 3), np.uint8)])
