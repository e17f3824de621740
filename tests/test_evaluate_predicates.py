"""Every predicate type on synthetic signals with known answers, and the measured values reported."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.evaluate.parse import parse_predicate
from harmon.evaluate.signals import ArraySignals

FPS = 30.0
KEYPOINTS = ("pelvis", "head", "left_hand", "right_hand", "left_shoulder", "right_shoulder")


def evaluate(raw: dict, **series):
    signals = ArraySignals({name.replace("__", "."): np.asarray(v, float) for name, v in series.items()}, FPS)
    return parse_predicate(raw, "t01", KEYPOINTS).evaluate(signals)


def hand_above_head(frames_up: int, total: int = 90):
    hand = np.full(total, 1.0)
    hand[10 : 10 + frames_up] = 1.8
    return {"pos__right_hand__z": hand, "pos__head__z": np.full(total, 1.55)}


HOLDS = {"type": "holds", "lhs": "pos.right_hand.z", "op": ">", "rhs": "pos.head.z", "for": 0.5}


def test_holds_passes_at_exactly_the_required_duration():
    result = evaluate(HOLDS, **hand_above_head(15))  # 15 frames = 0.5 s
    assert result.passed and result.measured == pytest.approx(0.5)
    result = evaluate(HOLDS, **hand_above_head(14))
    assert not result.passed and result.measured == pytest.approx(14 / 30, abs=1e-3)
    assert "longest 0.467 s" in result.summary()


def test_holds_with_numeric_rhs_and_offset():
    yaw = np.concatenate([np.zeros(20), np.full(20, -30.0), np.zeros(20)])
    looks_right = {"type": "holds", "lhs": "head.yaw", "op": "<", "rhs": -25, "for": 0.5}
    assert evaluate(looks_right, head__yaw=yaw).passed
    # offset shifts the threshold: -30 < -25 - 10 is false
    assert not evaluate({**looks_right, "offset": -10}, head__yaw=yaw).passed


def test_not_inverts_and_keeps_the_measured_value():
    result = evaluate({"type": "not", "pred": HOLDS}, **hand_above_head(30))
    assert not result.passed and result.measured == pytest.approx(1.0)
    assert result.summary().startswith("not (holds")
    assert evaluate({"type": "not", "pred": HOLDS}, **hand_above_head(5)).passed


def clap_distance(gaps_frames: list[int], touch_frames: int = 4) -> np.ndarray:
    parts = [np.full(10, 0.5)]
    for gap in gaps_frames:
        parts += [np.full(touch_frames, 0.05), np.full(gap, 0.5)]
    return np.concatenate(parts)


EPISODES = {"type": "episodes", "lhs": "dist.left_hand.right_hand", "op": "<", "rhs": 0.15, "min": 3}


def test_episodes_count_separate_claps():
    result = evaluate(EPISODES, dist__left_hand__right_hand=clap_distance([10, 10, 10]))
    assert result.passed and result.measured == 3
    result = evaluate(EPISODES, dist__left_hand__right_hand=clap_distance([10, 10]))
    assert not result.passed and result.measured == 2


def test_episodes_closer_than_a_tenth_of_a_second_merge():
    # gaps of 2 frames (0.067 s) join three touches into one; gaps of 3 frames (0.1 s) keep them apart
    merged = evaluate(EPISODES, dist__left_hand__right_hand=clap_distance([2, 2, 10]))
    assert merged.measured == 1 and not merged.passed
    apart = evaluate(EPISODES, dist__left_hand__right_hand=clap_distance([3, 3, 10]))
    assert apart.measured == 3 and apart.passed


def wave(amplitude: float, cycles: int, frames: int = 120) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi * cycles, frames)
    return 0.3 + amplitude * np.sin(t)


OSC = {"type": "oscillates", "signal": "pos.left_hand.y", "min_reversals": 2, "min_amplitude": 0.05}


def test_oscillates_thresholds_on_amplitude_and_count():
    assert evaluate(OSC, pos__left_hand__y=wave(0.06, 2)).measured == 4  # swings of 0.12 >= 0.05
    assert evaluate(OSC, pos__left_hand__y=wave(0.06, 1)).passed  # two reversals in one cycle
    small = evaluate(OSC, pos__left_hand__y=wave(0.02, 3))  # swings of 0.04 < 0.05
    assert not small.passed and small.measured == 0
    few = evaluate({**OSC, "min_reversals": 5}, pos__left_hand__y=wave(0.06, 2))
    assert not few.passed and few.measured == 4


def test_oscillates_with_when_counts_within_the_best_single_run():
    y = wave(0.06, 3, frames=180)  # extrema every 30 frames from frame 15
    z = np.full(180, 1.5)
    z[55:65] = 1.0  # the hand drops below the shoulder mid-wave, splitting the run
    shoulder = np.full(180, 1.3)
    pred = {**OSC, "min_reversals": 4, "when": {"lhs": "pos.left_hand.z", "op": ">", "rhs": "pos.left_shoulder.z"}}
    series = {"pos__left_hand__y": y, "pos__left_hand__z": z, "pos__left_shoulder__z": shoulder}
    whole = evaluate({**OSC, "min_reversals": 4}, **series)
    assert whole.measured == 6
    split = evaluate(pred, **series)
    assert split.measured == 3 and not split.passed  # frames 65..180 hold the best run
    assert evaluate(pred, **{**series, "pos__left_hand__z": np.full(180, 1.0)}).measured == 0


def test_delta_predicates_measure_change_from_the_first_frame():
    x = np.concatenate([np.linspace(0, 1.5, 60), np.linspace(1.5, 1.2, 30)])  # walk 1.5 m, step back
    final = evaluate({"type": "delta_final", "signal": "root.x", "min": 1.0}, root__x=x)
    assert final.passed and final.measured == pytest.approx(1.2)
    assert "change 1.2 m" in final.summary()
    assert not evaluate({"type": "delta_final", "signal": "root.x", "min": -0.2, "max": 0.2}, root__x=x).passed
    assert evaluate({"type": "delta_max", "signal": "root.x", "min": 1.4}, root__x=x).measured == pytest.approx(1.5)
    z = 0.9 - 0.15 * np.sin(np.linspace(0, np.pi, 50))  # squat 15 cm and stand up
    squat = evaluate({"type": "delta_min", "signal": "root.z", "max": -0.12}, root__z=z)
    assert squat.passed and squat.measured == pytest.approx(-0.15, abs=1e-3)
    assert not evaluate({"type": "delta_min", "signal": "root.z", "max": -0.2}, root__z=z).passed


def test_max_and_min_bound_the_extreme_value():
    pitch = 25 * np.sin(np.linspace(0, np.pi, 40))
    bow = evaluate({"type": "max", "signal": "torso.pitch", "min": 20}, torso__pitch=pitch)
    assert bow.passed and bow.measured == pytest.approx(25, abs=0.1)
    assert "deg" in bow.summary()
    assert not evaluate({"type": "max", "signal": "torso.pitch", "min": 30}, torso__pitch=pitch).passed
    assert evaluate({"type": "min", "signal": "torso.pitch", "max": 0.0}, torso__pitch=pitch).passed
    assert not evaluate({"type": "min", "signal": "torso.pitch", "max": -1.0}, torso__pitch=pitch).passed


def test_all_and_any_combine_children():
    yaw = np.linspace(0, -170, 60)  # a turn around to the right
    around = {
        "type": "any",
        "preds": [
            {"type": "delta_final", "signal": "root.yaw", "min": 135},
            {"type": "delta_final", "signal": "root.yaw", "max": -135},
        ],
    }
    result = evaluate(around, root__yaw=yaw)
    assert result.passed and result.measured == 1 and len(result.children) == 2
    both = evaluate({"type": "all", "preds": around["preds"]}, root__yaw=yaw)
    assert not both.passed and both.measured == 1
    assert both.summary().count("change -170 deg") == 2


def test_a_predicate_on_a_missing_part_is_not_applicable_and_decides_nothing():
    from harmon.evaluate.parse import parse_predicates
    from harmon.evaluate.predicates import evaluate_on_robot

    class ThreeFingers(ArraySignals):
        def missing(self, name: str) -> str | None:
            return "the robot's right hand has no ring finger" if name == "curl.right_ring" else None

    signals = ThreeFingers({"curl.right_ring": np.zeros(10), "curl.right_index": np.ones(10)}, fps=10.0)
    raw = [
        {"type": "holds", "lhs": "curl.right_index", "op": ">", "rhs": 0.6, "for": 0.5},
        {"type": "not", "pred": {"type": "holds", "lhs": "curl.right_ring", "op": "<", "rhs": 0.6, "for": 0.5}},
    ]
    index, ring = (evaluate_on_robot(p, signals) for p in parse_predicates(raw, "p", ("pelvis",)))
    assert index.passed and index.applicable
    assert not ring.applicable and ring.missing == "the robot's right hand has no ring finger"
    assert ring.to_dict()["not_applicable"] == ring.missing and "not applicable" in ring.summary()
