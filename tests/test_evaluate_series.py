"""Runs of a condition and reversal counting, on series with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.evaluate.series import count_reversals, longest_run, merge_runs, runs, turning_points


def test_runs_are_half_open_ranges_of_true_frames():
    mask = np.array([0, 1, 1, 0, 0, 1, 0, 1, 1, 1], dtype=bool)
    assert runs(mask) == [(1, 3), (5, 6), (7, 10)]
    assert runs(np.zeros(5, bool)) == []
    assert runs(np.ones(4, bool)) == [(0, 4)]


def test_longest_run_counts_frames_over_fps():
    mask = np.zeros(60, bool)
    mask[10:25] = True  # 15 frames at 30 fps
    assert longest_run(mask, 30.0) == pytest.approx(0.5)
    assert longest_run(np.zeros(3, bool), 30.0) == 0.0


def test_runs_closer_than_a_tenth_of_a_second_merge():
    # at 30 fps: 2 false frames (0.067 s) merge, 3 false frames (0.1 s) do not
    spans = [(0, 5), (7, 10), (13, 20)]
    assert merge_runs(spans, 30.0, 0.1) == [(0, 10), (13, 20)]
    assert merge_runs(spans, 10.0, 0.1) == spans  # at 10 fps every gap is >= 0.2 s


@pytest.mark.parametrize("cycles", [1, 2, 3, 5])
def test_a_sine_reverses_twice_per_cycle(cycles):
    t = np.linspace(0.0, cycles * 2 * np.pi, 400)
    wave = 0.1 * np.sin(t)  # amplitude 0.1: swings of 0.2 between extrema, 0.1 at the ends
    assert count_reversals(wave, 0.05) == 2 * cycles
    assert count_reversals(wave, 0.19) == 2 * cycles - 2  # the half swings at both ends (0.1) are too small
    assert count_reversals(wave, 0.25) == 0


def test_noise_smaller_than_the_amplitude_is_ignored():
    rng = np.random.default_rng(0)
    t = np.linspace(0.0, 4 * np.pi, 600)
    noisy = 10.0 * np.sin(t) + rng.uniform(-1.0, 1.0, t.size)
    assert count_reversals(noisy, 5.0) == 4
    assert count_reversals(rng.uniform(-1.0, 1.0, 600), 5.0) == 0


def test_turning_points_alternate_and_swings_meet_the_amplitude():
    values = np.array([0.0, 0.3, 1.0, 0.2, -1.0, -0.5, 1.2, 1.1, 0.0])
    points = turning_points(values, 0.5)
    assert points == [0, 2, 4, 6]
    swings = np.abs(np.diff(values[points]))
    assert np.all(swings >= 0.5)


def test_a_monotonic_signal_has_no_reversal():
    assert count_reversals(np.linspace(0, 5, 50), 0.1) == 0
    assert count_reversals(np.array([]), 0.1) == 0
