"""The shared execution clock: plain where the motion fits, slowed where it does not."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.execute.timeline import build_timeline, uniform_timeline


def test_uniform_timeline_plays_the_motion_at_its_own_speed():
    tl = uniform_timeline(3.0, 50.0)
    assert tl.num_ticks == 151 and tl.duration == pytest.approx(3.0)
    assert np.allclose(tl.motion_time, tl.times) and not tl.stretched


def test_slowdown_stretches_only_around_the_fast_part():
    duration, rate = 6.0, 50.0
    s = np.linspace(0, duration, 601)
    need = np.where((s > 2.0) & (s < 3.0), 2.0, 1.0)  # one second needs half speed
    tl = build_timeline(duration, rate, need)
    assert duration + 1.0 <= tl.duration <= duration + 1.6  # the fast second, eased in and out
    rate_of_motion = np.gradient(tl.motion_time, tl.times)
    fast_part = (tl.motion_time > 2.2) & (tl.motion_time < 2.8)
    assert np.all(rate_of_motion[fast_part] < 0.55)  # at most half speed where it was needed
    assert np.all(rate_of_motion[tl.motion_time < 1.0] > 0.99)  # untouched far from it
    assert tl.motion_time[-1] == duration and np.all(np.diff(tl.motion_time) >= 0)


def test_slowdown_is_capped():
    tl = build_timeline(2.0, 50.0, np.full(10, 100.0), max_scale=3.0)
    assert tl.scale.max() == pytest.approx(3.0) and tl.duration == pytest.approx(6.0, abs=0.05)


@pytest.mark.parametrize("rate", [0.0, -5.0, float("nan")])
def test_bad_rate_is_an_input_error(rate):
    with pytest.raises(InputError, match="rate"):
        uniform_timeline(1.0, rate)
