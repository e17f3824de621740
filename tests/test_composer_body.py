"""The composer's body: adult proportions, bones that keep their length, reachable IK."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.motion.generators.composer.body import Body, two_bone
from harmon.skeleton import INDEX
from tests.composer_geometry import bone_lengths, motion


def test_standing_body_is_an_adult_on_the_floor():
    j, _ = motion("a person stands still")
    first = j[0]
    assert 1.48 < first[INDEX["head"], 2] < 1.62  # head joint (skull base); the crown is ~18 cm higher
    assert first[INDEX["pelvis"], 2] == pytest.approx(Body().pelvis_height, abs=0.03)
    feet = first[[INDEX["l_foot"], INDEX["r_foot"]], 2]
    assert np.all(np.abs(feet) < 0.01)  # toe joints on the floor
    assert first[INDEX["l_hip"], 1] > first[INDEX["r_hip"], 1]  # +y is the person's left


@pytest.mark.parametrize(
    "text",
    ["a person runs forward", "someone does jumping jacks", "a man kicks high with the right leg", "she bows deeply"],
)
def test_bones_keep_their_length_in_every_frame(text):
    lengths = bone_lengths(motion(text)[0])
    assert np.ptp(lengths, axis=0).max() < 1e-6


def test_two_bone_chain_reaches_a_reachable_target_and_bends_toward_the_pole():
    root = np.zeros(3)
    target = np.array([0.3, 0.0, -0.6])
    mid, end = two_bone(root, target, np.array([1.0, 0.0, 0.0]), 0.4, 0.4)
    assert np.allclose(end, target, atol=1e-9)
    assert np.linalg.norm(mid - root) == pytest.approx(0.4)
    assert np.linalg.norm(end - mid) == pytest.approx(0.4)
    assert mid[0] > 0.3  # bent forward, toward the pole


def test_a_taller_body_is_scaled():
    tall = Body(height=1.9)
    assert tall.leg == pytest.approx(Body().leg * 1.9 / 1.72)
