"""The contact schedule of a standing motion, from its sole heights."""

from __future__ import annotations

import numpy as np

from harmon.execute.physics.schedule import contact_schedule


def test_a_lifted_foot_is_up_and_a_graze_shorter_than_the_shortest_phase_is_merged():
    rate = 50.0
    heights = np.zeros((200, 2))
    heights[50:150, 0] = 0.1  # the left foot up for 2 s
    heights[170:173, 1] = 0.05  # the right grazes up for 0.06 s
    down = contact_schedule(heights, rate, contact_height=0.025, min_phase_s=0.25)
    assert not down[50:150, 0].any() and down[:50, 0].all() and down[150:, 0].all()
    assert down[:, 1].all()


def test_a_flight_keeps_both_feet_on_the_floor():
    heights = np.full((100, 2), 0.2)
    heights[:20] = heights[80:] = 0.0
    down = contact_schedule(heights, 50.0, contact_height=0.025, min_phase_s=0.1)
    assert down.all()


def test_a_kick_is_not_a_step_but_a_foot_put_down_elsewhere_is():
    from harmon.execute.physics.motion_reference import MotionReference

    n = 100
    feet = np.tile(np.eye(4), (n, 2, 1, 1))
    feet[:, 1, 1, 3] = -0.2
    down = np.ones((n, 2), dtype=bool)
    down[30:60, 0] = False
    feet[30:60, 0, 0, 3] = 0.4  # the left foot kicks forward in the air and comes back
    ref = MotionReference(
        rate=50.0,
        com=np.zeros((n, 3)),
        feet=feet,
        down=down,
        trunk=np.tile(np.eye(3), (n, 1, 1)),
        legs=np.zeros((n, 12)),
        leg_joints=(),
        flight_share=0.0,
        flight=np.zeros(n, dtype=bool),
    )
    assert not ref.steps_during(0.0, 1.98)
    feet[60:, 0, 0, 3] = 0.25  # ... and lands 25 cm ahead
    assert ref.steps_during(0.0, 1.98)
