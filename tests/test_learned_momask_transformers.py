"""MoMask's masked and residual transformers on the fixtures: logits, guidance, shared weight stacks."""

from __future__ import annotations

import torch

from tests.learned_cases import (
    FORWARD,
    GUIDED,
    assert_close,
    mask_transformer,
    momask_cases,
    residual_transformer,
    tensor,
)


def test_masked_transformer_logits_equal_the_reference():
    model, c = mask_transformer(), momask_cases()
    ids, text, padded = tensor(c["mtrans_ids"]), tensor(c["mtrans_cond_embed"]), tensor(c["mtrans_padding_mask"])
    assert (model.mask_id, model.pad_id) == (32, 33)
    with torch.no_grad():
        assert_close(model(ids, text, padded).transpose(1, 2), c["mtrans_logits_cond"], FORWARD)
        assert_close(model(ids, text, padded, uncond=True).transpose(1, 2), c["mtrans_logits_uncond"], FORWARD)
        guided = model.guided(ids, text, padded, float(c["mtrans_cond_scale"]))
    assert_close(guided.transpose(1, 2), c["mtrans_logits_cfg"], GUIDED)


def test_residual_transformer_weights_history_and_logits_equal_the_reference():
    model, c = residual_transformer(), momask_cases()
    assert_close(model.embed_weights(), c["rtrans_token_embed_weight"], 0.0)
    assert_close(model.output_weights(), c["rtrans_output_proj_weight"], 0.0)
    assert torch.equal(model.output_weights()[0], model.embed_weights()[1])  # layer j's output is layer j+1's input
    q, ids = int(c["rtrans_q_id"]), tensor(c["rtrans_ids"])
    history = sum(model.embed_weights()[i][ids[..., i]] for i in range(q))
    assert_close(history, c["rtrans_history_sum"], FORWARD)
    text, padded = tensor(c["rtrans_cond_embed"]), tensor(c["rtrans_padding_mask"])
    history = tensor(c["rtrans_history_sum"])
    with torch.no_grad():
        assert_close(model(history, q, text, padded).transpose(1, 2), c["rtrans_logits_cond"], FORWARD)
        assert_close(model(history, q, text, padded, uncond=True).transpose(1, 2), c["rtrans_logits_uncond"], FORWARD)
        guided = model.guided(history, q, text, padded, float(c["rtrans_cond_scale"]))
    assert guided.shape == (2, 10, 33)  # the pad token is a legal prediction
    assert_close(guided.transpose(1, 2), c["rtrans_logits_cfg"], GUIDED)
