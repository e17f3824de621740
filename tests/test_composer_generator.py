"""The composer behind the generator interface: canonical frame, determinism, durations, bad input."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harmon.errors import InputError
from harmon.motion.generators import get_generator
from harmon.motion.generators.base import GeneratedMotion
from harmon.motion.generators.composer import ComposerGenerator, plan_motion
from harmon.skeleton import FOOT_JOINTS, INDEX
from tests.composer_geometry import heading, travel


def test_registered_as_composer_and_returns_a_canonical_human_motion():
    gen = get_generator("composer")
    out = gen.generate("a person waves with the left hand and then walks forward", seed=3)
    assert isinstance(out, GeneratedMotion)
    human = out.human
    assert human.fps == 30.0 and human.source == "composer"
    assert np.allclose(human.joints[0, INDEX["pelvis"], :2], 0.0, atol=1e-9)
    assert abs(heading(human.joints)[0]) < 0.5  # facing +x at frame 0
    assert human.joints[:, list(FOOT_JOINTS), 2].min() > -0.01
    assert [a["kind"] for a in out.plan["actions"]] == ["wave", "walk"]
    assert out.unparsed == ()


def test_same_seed_same_motion_other_seed_small_natural_differences():
    gen = ComposerGenerator()
    a = gen.generate("a person jumps and then claps", seed=7)
    b = gen.generate("a person jumps and then claps", seed=7)
    c = gen.generate("a person jumps and then claps", seed=8)
    assert np.array_equal(a.human.joints, b.human.joints)
    assert a.plan == c.plan
    diff = np.abs(a.human.joints - c.human.joints).max()
    assert 1e-4 < diff < 0.12  # [m]


def test_requested_duration_is_met_by_doing_more_not_by_standing():
    gen = ComposerGenerator()
    out = gen.generate("someone walks forward", duration=9.0)
    assert out.human.num_frames == 9 * 30 + 1
    assert out.plan["fit"] == "stretched"
    assert travel(out.human.joints)[-1, 0] > 6.0  # kept walking
    short = gen.generate("a person bows then squats then jumps", duration=2.0)
    assert short.human.num_frames == 61
    assert short.plan["fit"] in ("compressed", "trimmed")
    padded = gen.generate("a person kicks", duration=8.0)
    assert padded.plan["fit"] == "padded"


def test_idle_motion_for_a_description_with_nothing_understood():
    out = ComposerGenerator().generate("zorblax quuxes the frobnicator", duration=5.0)
    assert out.plan["idle"] is True and out.plan["notes"]
    j = out.human.joints
    assert np.linalg.norm(travel(j)[-1]) < 0.05
    moving = np.abs(j - j[0]).max()
    assert 0.002 < moving < 0.08  # breathing and sway, nothing more
    assert out.unparsed == ("zorblax quuxes the frobnicator",)
    empty = ComposerGenerator().generate("")
    assert empty.plan["idle"] is True and empty.human.duration > 2.0


@pytest.mark.parametrize("duration", [-1.0, 0.0, math.nan, math.inf, "long", 1e6])
def test_bad_duration_is_a_clear_input_error(duration):
    with pytest.raises(InputError, match="duration"):
        ComposerGenerator().generate("a person walks", duration=duration)


def test_bad_text_seed_and_options_are_input_errors():
    with pytest.raises(InputError, match="description"):
        ComposerGenerator().generate(42)  # type: ignore[arg-type]
    with pytest.raises(InputError, match="seed"):
        ComposerGenerator().generate("a person walks", seed=1.5)  # type: ignore[arg-type]
    with pytest.raises(InputError, match="unknown option"):
        ComposerGenerator(colour="red")
    with pytest.raises(InputError, match="fps"):
        ComposerGenerator(fps=0)


def test_frame_rate_and_body_height_options():
    out = ComposerGenerator(fps=20, height=1.9).generate("a person stands still", duration=3.0)
    assert out.human.num_frames == 61 and out.human.fps == 20.0
    assert out.human.joints[0, INDEX["head"], 2] > 1.6


def _captions(shared_data):
    path = shared_data / "kitml" / "test_texts.tsv"
    if not path.exists():
        pytest.skip(f"{path} not found")
    with open(path, newline="", encoding="utf-8") as f:
        return [(float(r[1]), r[2]) for r in list(csv.reader(f, delimiter="\t"))[1:]]


def test_kitml_captions_are_mostly_understood(shared_data):
    captions = _captions(shared_data)
    assert len(captions) == 1558
    understood = sum(bool([a for a in plan_motion(t, d).actions if a.kind != "idle"]) for d, t in captions)
    assert understood / len(captions) >= 0.95


def test_kitml_captions_give_valid_motions_of_their_duration(shared_data):
    gen = ComposerGenerator()
    for seconds, text in _captions(shared_data)[::25]:
        human = gen.generate(text, duration=seconds).human
        assert human.num_frames == int(round(seconds * 30)) + 1, text
        assert np.all(np.isfinite(human.joints))
        assert human.joints[:, list(FOOT_JOINTS), 2].min() > -0.02, text


_PHRASES = [
    "walks forward",
    "turns left",
    "waves",
    "jumps twice",
    "kicks with the right leg",
    "claps",
    "squats",
    "bows",
    "runs in a circle",
    "picks up a box",
    "dances",
    "stands on one leg",
    "nods",
    "throws a ball",
    "and then",
    "while",
    "slowly",
    "3 times",
    "to the left",
    "with both hands",
    "backwards",
    "spins around",
    "plays the violin",
]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    parts=st.lists(st.sampled_from(_PHRASES) | st.text(max_size=8), min_size=1, max_size=8),
    duration=st.none() | st.floats(min_value=0.05, max_value=20.0),
    seed=st.integers(min_value=0, max_value=2**31),
)
def test_any_description_gives_a_valid_motion(parts, duration, seed):
    human = ComposerGenerator().generate("a person " + " ".join(parts), duration=duration, seed=seed).human
    assert np.all(np.isfinite(human.joints))
    if duration is not None:
        assert human.num_frames == int(round(duration * 30)) + 1
    assert human.joints[:, list(FOOT_JOINTS), 2].min() > -0.02
