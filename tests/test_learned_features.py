"""Around the networks: MDM's text cut, de-normalisation and joints as the reference post-processes them."""

from __future__ import annotations

import numpy as np
import pytest

from harmon.errors import InputError
from harmon.motion.generators.learned.clip_text import load_clip_text
from harmon.motion.generators.learned.features import FPS, denormalise, load_stats, text_features, to_motion
from harmon.motion.importers.hml263 import recover_from_ric
from tests.learned_cases import (
    CLIP,
    FORWARD,
    HUMANML3D,
    TEXTS,
    assert_close,
    humanml3d_stats,
    mdm_cases,
    momask_cases,
    need_fixtures,
)


def test_text_features_use_the_22_token_cut_for_mdm_and_77_for_momask():
    need_fixtures()
    half, full = load_clip_text(CLIP, half=True), load_clip_text(CLIP)
    for row, text in enumerate(TEXTS):
        assert_close(text_features(half, text, 22)[0], mdm_cases()["text_embed"][0, row], 5e-3)
        assert_close(text_features(full, text)[0], momask_cases()["text_embed"][row], FORWARD)


def test_denormalised_features_and_joints_equal_mdm_post_processing():
    c = mdm_cases()
    mean, std = humanml3d_stats()
    features = np.stack([denormalise(c["sample10_final"][b, :, 0].T, mean, std) for b in range(2)])  # (B, T, 263)
    assert_close(features[:, None], c["post_denormalized"], FORWARD)
    joints = np.stack([recover_from_ric(f) for f in features])  # (B, T, 22, 3) Y up
    assert_close(joints, c["post_joints_btj3"], FORWARD)
    assert_close(joints.transpose(0, 2, 3, 1), c["post_joints_b22_3_t"], FORWARD)


def test_features_become_a_canonical_motion_at_20_fps():
    c = mdm_cases()
    mean, std = humanml3d_stats()
    motion = to_motion(denormalise(c["sample10_final"][1, :, 0].T, mean, std), "mdm:test", "a man jumps.")
    assert motion.fps == FPS == 20.0 and motion.num_frames == 40 and motion.text == "a man jumps."
    assert abs(motion.joints[0, 0, 0]) < 1e-9 and abs(motion.joints[0, 0, 1]) < 1e-9  # pelvis over the origin


def test_statistics_must_be_263_values(tmp_path):
    need_fixtures()
    mean, std = load_stats(HUMANML3D / "Mean.npy", HUMANML3D / "Std.npy")
    assert mean.shape == std.shape == (263,) and mean.dtype == np.float32
    np.save(tmp_path / "Mean.npy", np.zeros(10))
    with pytest.raises(InputError, match=r"must hold \(263,\) HumanML3D statistics"):
        load_stats(tmp_path / "Mean.npy", HUMANML3D / "Std.npy")
    with pytest.raises(InputError, match="statistics file is missing"):
        load_stats(tmp_path / "absent.npy", HUMANML3D / "Std.npy")
