"""The whole 10-step guided sampling run of the fixtures, every draw injected."""

from __future__ import annotations

import torch

from harmon.motion.generators.learned.diffusion import make_schedule
from harmon.motion.generators.learned.mdm_sampler import Conditioning, generator_noise, sample
from tests.learned_cases import GUIDED, assert_close, mdm_cases, mdm_model, tensor


def _recorded_noise():
    c = mdm_cases()
    draws = [tensor(c["sample10_noise_init"]), *tensor(c["sample10_step_noise"])]
    return lambda shape: draws.pop(0), draws


def test_ten_step_run_equals_the_reference_after_the_first_step_and_at_the_end():
    c = mdm_cases()
    noise, left = _recorded_noise()
    cond = Conditioning(
        tensor(c["sample10_text_embed"][0]), tensor(c["sample10_scale"]), tensor(c["sample10_mask"])[:, 0, 0]
    )
    first: list[torch.Tensor] = []
    done: list[int] = []
    out = sample(
        mdm_model(), make_schedule("cosine", 10), cond, (2, 263, 1, 40), noise, lambda d, n: done.append(d), first
    )
    assert list(c["sample10_timesteps"]) == list(range(9, -1, -1)) and done == list(range(1, 11))
    assert left == []  # 1 + 10 draws, the last step's too
    assert_close(first[0], c["sample10_x_after_first_step"], GUIDED)
    assert_close(out, c["sample10_final"], GUIDED)


def test_same_seed_same_sample_and_other_seed_other_sample():
    c = mdm_cases()
    model, schedule = mdm_model(), make_schedule("cosine", 10, 4)
    cond = Conditioning(tensor(c["text_embed"][0]), None)

    def run(seed):
        return sample(model, schedule, cond, (2, 263, 1, 12), generator_noise(torch.Generator().manual_seed(seed)))

    assert torch.equal(run(5), run(5))
    assert (run(5) - run(6)).abs().max() > 0.1
