"""MoMask's two full generation runs of the fixtures (Gumbel and categorical), every draw injected."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from harmon.motion.generators.learned.momask_sampler import (
    GeneratorDraws,
    MaskedSettings,
    ResidualSettings,
    generate_base,
    generate_residual,
    gumbel_argmax,
    top_k,
)
from harmon.motion.importers.hml263 import recover_from_ric
from tests.learned_cases import (
    FORWARD,
    GUIDED,
    assert_close,
    mask_transformer,
    momask_cases,
    residual_transformer,
    rvq_model,
    tensor,
    vq_stats,
)


class Recorded:
    """Draws replayed from the fixtures; checks the probabilities a categorical draw is taken from."""

    def __init__(self, uniforms=(), categorical=(), probs=None):
        self.uniforms, self.categoricals, self.probs = list(uniforms), list(categorical), probs

    def uniform(self, shape):
        value = self.uniforms.pop(0)
        assert tuple(value.shape) == shape
        return value

    def categorical(self, probs):
        expected = self.probs.pop(0)
        assert_close(probs / probs.sum(-1, keepdim=True), expected, FORWARD)  # float32 softmax: CPU-dependent ulps
        return self.categoricals.pop(0)


@pytest.mark.parametrize("kind", ["gumbel", "categorical"])
def test_generation_run_equals_the_reference_step_by_step(kind):
    c = momask_cases()

    def g(name):
        return c[f"gen_{kind}_{name}"]

    settings = MaskedSettings(
        int(g("time_steps")),
        float(g("cond_scale")),
        float(g("temperature")),
        float(g("topk_filter_thres")),
        kind == "gumbel",
    )
    if kind == "gumbel":
        draws = Recorded(uniforms=tensor(g("mask_uniform")))
    else:
        draws = Recorded(categorical=tensor(g("mask_cat_draws")), probs=list(g("mask_cat_probs")))
    text, lengths = tensor(g("texts_embed")), tensor(g("token_lens"))
    trace: dict = {}
    base = generate_base(mask_transformer(), text, lengths, settings, draws, trace)
    assert [t.numpy().tolist() for t in trace["ids_in"]] == g("mask_step_ids_in").tolist()
    assert np.array_equal(np.stack(trace["num_masked"]), g("mask_step_num_masked"))
    for step, logits in enumerate(trace["logits"]):
        assert_close(logits.transpose(1, 2), g("mask_step_logits_cfg")[step], GUIDED)
    assert np.array_equal(base.numpy(), g("base_ids")) and (base[1, 7:] == -1).all()
    residual_trace: dict = {}
    res = ResidualSettings(float(g("res_cond_scale")), float(g("res_temperature")))
    ids = generate_residual(
        residual_transformer(), base, text, lengths, res, Recorded(tensor(g("res_uniform"))), residual_trace
    )
    for layer in range(5):
        assert_close(residual_trace["history"][layer], g("res_step_history_sum")[layer], FORWARD)
        assert_close(residual_trace["logits"][layer].transpose(1, 2), g("res_step_logits_cfg")[layer], GUIDED)
    assert np.array_equal(ids.numpy(), g("all_ids"))
    with torch.no_grad():
        decoded = rvq_model().decode(ids)
    assert_close(decoded, g("decoded_normalized"), FORWARD)
    mean, std = vq_stats()
    features = decoded.numpy() * std + mean
    for k, frames in enumerate(g("m_lens")):
        assert_close(recover_from_ric(features[k, :frames]), g(f"joints_{k}"), FORWARD)


def test_top_k_keeps_four_of_thirty_two_and_gumbel_follows_the_noise():
    logits = torch.arange(32.0).repeat(2, 1)
    kept = top_k(logits, 0.9)
    assert int(torch.isfinite(kept).sum(-1)[0]) == 4 and torch.equal(kept[0, -4:], logits[0, -4:])
    uniform = torch.full((2, 32), 0.5)
    uniform[1, 28] = 1.0 - 1e-7  # a near-1 draw gives a large Gumbel value
    assert gumbel_argmax(kept, 1.0, uniform).tolist() == [31, 28]


def test_generator_draws_repeat_with_the_seed():
    model, c = mask_transformer(), momask_cases()
    text, lengths = tensor(c["gen_gumbel_texts_embed"]), tensor(c["gen_gumbel_token_lens"])

    def run(seed):
        return generate_base(
            model, text, lengths, MaskedSettings(steps=6), GeneratorDraws(torch.Generator().manual_seed(seed))
        )

    assert torch.equal(run(3), run(3))
    assert not torch.equal(run(3), run(4))
