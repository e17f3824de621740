"""The canonical frame: pelvis over the origin, facing +x, floor at z = 0, z up by rotation only."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import ShapeError, UnknownNameError
from harmon.geometry import rot_z
from harmon.motion.canonical import (
    canonicalize,
    detect_up_axis,
    facing_yaw,
    floor_height,
    up_axis_rotation,
    yup_to_zup,
    zup_to_yup,
)
from harmon.skeleton import INDEX
from tests.human_body import rest_body_yup, swaying_motion_yup


def test_yup_to_zup_is_a_rotation_taking_y_to_z():
    assert np.allclose(yup_to_zup([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0])
    assert np.allclose(zup_to_yup(yup_to_zup([0.3, -0.2, 0.7])), [0.3, -0.2, 0.7])
    body = yup_to_zup(rest_body_yup())
    # a Y-up body facing +Z has its left on +X; turned Z up it must still be a left (not a mirror)
    assert np.isclose(np.degrees(facing_yaw(body[None]))[0], -90.0, atol=2.0)


@pytest.mark.parametrize("up", ["x", "y", "z", "-x", "-y", "-z", "+Y"])
def test_up_axis_rotation_lifts_that_axis_and_never_mirrors(up):
    rot = up_axis_rotation(up)
    axis = np.zeros(3)
    axis["xyz".index(up[-1].lower())] = -1.0 if up.startswith("-") else 1.0
    assert np.allclose(rot @ axis, [0.0, 0.0, 1.0])
    assert np.isclose(np.linalg.det(rot), 1.0)


def test_unknown_up_axis_lists_the_valid_ones():
    with pytest.raises(UnknownNameError, match="valid: -x"):
        up_axis_rotation("w")


def test_detect_up_axis_finds_where_the_head_is():
    body = rest_body_yup()[None]
    assert detect_up_axis(body) == "y"
    assert detect_up_axis(yup_to_zup(body)) == "z"
    assert detect_up_axis(-body) == "-y"


def test_canonicalize_puts_pelvis_over_origin_facing_x_on_the_floor():
    motion = yup_to_zup(swaying_motion_yup())  # walks towards -y, floor at -5 mm
    turned = motion @ rot_z(0.7).T + np.array([3.0, -2.0, 0.25])
    canon = canonicalize(turned)
    assert np.allclose(canon[0, INDEX["pelvis"], :2], 0.0, atol=1e-9)
    assert abs(np.degrees(facing_yaw(canon[:1])[0])) < 1e-6
    assert abs(canon[:, [7, 8, 10, 11], 2].min()) < 1e-9
    # the body walked forward, so the pelvis ends on +x (1 m/s for ~2 s), not sideways
    assert canon[-1, INDEX["pelvis"], 0] == pytest.approx(1.95, abs=1e-6)
    assert abs(canon[-1, INDEX["pelvis"], 1]) < 1e-6
    # left is +y when facing +x
    assert canon[0, INDEX["l_hip"], 1] > 0.05 > -0.05 > canon[0, INDEX["r_hip"], 1]
    # the same motion from any start gives the same canonical motion (rigid, lengths kept)
    assert np.allclose(canonicalize(motion), canon, atol=1e-9)


def test_floor_ignores_a_few_glitched_frames():
    motion = yup_to_zup(swaying_motion_yup(frames=200))
    glitched = motion.copy()
    glitched[17, INDEX["l_foot"], 2] -= 0.5  # one frame with a foot 50 cm under the floor
    assert floor_height(glitched) == pytest.approx(floor_height(motion), abs=1e-3)
    assert canonicalize(glitched)[16, INDEX["l_foot"], 2] == pytest.approx(0.0, abs=1e-3)


def test_canonicalize_rejects_wrong_shape():
    with pytest.raises(ShapeError, match=r"\(T, 22, 3\)"):
        canonicalize(np.zeros((5, 21, 3)))
