"""MDM's denoiser on the fixtures: conditional, unconditional and guided x0, with and without frame masks."""

from __future__ import annotations

import torch

from harmon.motion.generators.learned.mdm_model import DenoiserConfig
from harmon.motion.generators.learned.mdm_sampler import Conditioning, predict_x0
from tests.learned_cases import (
    FORWARD,
    GUIDED,
    MDM_MODEL,
    assert_close,
    load_state,
    mdm_cases,
    mdm_model,
    need_fixtures,
    tensor,
)


def _inputs():
    c = mdm_cases()
    return tensor(c["fwd_x"]), tensor(c["fwd_t"]), tensor(c["text_embed"][0])


def test_conditional_unconditional_and_guided_predictions_equal_the_reference():
    model, c = mdm_model(), mdm_cases()
    x, t, text = _inputs()
    with torch.no_grad():
        assert_close(model(x, t, text), c["fwd_out_cond"], FORWARD)
        assert_close(model(x, t, text, uncond=True), c["fwd_out_uncond"], FORWARD)
    guided = predict_x0(model, x, t, Conditioning(text, tensor(c["fwd_scale"])))
    assert_close(guided, c["fwd_out_cfg"], GUIDED)


def test_masked_frames_are_not_attended_to_but_still_predicted():
    model, c = mdm_model(), mdm_cases()
    x, t, text = _inputs()
    valid = tensor(c["fwdmask_mask"])[:, 0, 0]  # (B, T): lengths 40 and 27
    with torch.no_grad():
        assert_close(model(x, t, text, valid), c["fwd_out_cond"], FORWARD)  # mask_frames off: mask ignored
        model.config = DenoiserConfig(latent_dim=64, layers=2, mask_frames=True)
        assert_close(model(x, t, text, valid), c["fwdmask_out_cond"], FORWARD)
        assert_close(model(x, t, text, valid, uncond=True), c["fwdmask_out_uncond"], FORWARD)
        # frames past a motion's length do not change its real frames
        changed = x.clone()
        changed[1, :, :, 27:] += 5.0
        torch.testing.assert_close(model(changed, t, text, valid)[1, ..., :27], model(x, t, text, valid)[1, ..., :27])


def test_positional_encoding_is_rebuilt_equal_to_the_saved_one():
    need_fixtures()
    saved = load_state(MDM_MODEL, [])["sequence_pos_encoder.pe"]  # (5000, 1, 64)
    rebuilt = mdm_model().pe
    # equal up to the few-ulp differences of float32 sin between CPUs, which grow with position
    torch.testing.assert_close(rebuilt[:200], saved[:200, 0], atol=1e-5, rtol=0)
    torch.testing.assert_close(rebuilt, saved[:, 0], atol=5e-4, rtol=0)
