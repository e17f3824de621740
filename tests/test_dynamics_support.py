"""Support polygons: hulls of sole corners, margins inside and out, projections onto the polygon."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.dynamics.support import hull, inside, project, project_many, signed_margin

SQUARE = np.array([[0.0, 0.0], [0.2, 0.0], [0.2, 0.1], [0.0, 0.1]])


def test_the_hull_of_two_soles_spans_both():
    left = SQUARE + [0.0, 0.1]
    polygon = hull(np.concatenate([SQUARE, left, [[0.1, 0.05]]]))  # an inner point is dropped
    assert len(polygon) == 4
    assert inside(np.array([0.1, 0.1]), polygon)  # between the soles
    assert not inside(np.array([0.25, 0.1]), polygon)


def test_margins_are_positive_inside_and_negative_outside():
    assert signed_margin(np.array([0.1, 0.05]), hull(SQUARE)) == pytest.approx(0.05)
    assert signed_margin(np.array([0.1, 0.13]), hull(SQUARE)) == pytest.approx(-0.03)
    assert signed_margin(np.array([0.23, 0.14]), hull(SQUARE)) == pytest.approx(-0.05)  # off a corner


def test_a_sole_on_its_edge_is_a_segment_nothing_is_inside():
    edge = hull(np.array([[0.0, 0.0], [0.2, 0.0], [0.1, 0.0]]))
    assert len(edge) == 2
    assert signed_margin(np.array([0.1, 0.0]), edge) == pytest.approx(0.0)
    assert signed_margin(np.array([0.1, 0.02]), edge) == pytest.approx(-0.02)


def test_points_outside_go_to_the_nearest_boundary_point_and_inside_stay():
    polygon = hull(SQUARE)
    assert np.allclose(project(np.array([0.1, 0.3]), polygon), [0.1, 0.1])
    assert np.allclose(project(np.array([0.05, 0.05]), polygon), [0.05, 0.05])
    points = np.array([[0.1, 0.3], [0.05, 0.05], [-0.1, -0.1]])
    assert np.allclose(project_many(points, polygon), [[0.1, 0.1], [0.05, 0.05], [0.0, 0.0]])
